"""The fallback share per run (summary.json fallbacks / layout_calls, fallbacks_by_reason) and the
report's flag for runs where more than 5 % of the layout calls fell back."""

import pytest

from exploration_experiments.reports import layout_fallbacks
from exploration_experiments.reports import summary_table
from exploration_experiments.reports.experiment_report import write_report
from synthetic_results import episode_with, report_top


def episode(out, strategy, seed, layout_calls, fallbacks, by_reason=None):
    """A run with these counts; without `by_reason` its summary is as written before the key existed."""
    update = {"layout_calls": layout_calls, "fallbacks": fallbacks}
    if by_reason is not None:
        update["fallbacks_by_reason"] = by_reason
    return episode_with(out, strategy, seed, update)


top_of = report_top


@pytest.mark.parametrize("calls, fallbacks, flagged", [
    (19, 1, True),      # 5.3 %: just above
    (100, 6, True),
    (20, 1, False),     # exactly 5 %: not more than
    (21, 1, False),     # 4.8 %: just below
    (100, 5, False),
    (12, 0, False),
])
def test_flag_is_more_than_five_percent_of_the_layout_calls(calls, fallbacks, flagged):
    row = {"strategy": "layout", "layout_calls": calls, "fallbacks": fallbacks}
    assert layout_fallbacks.share(row) == pytest.approx(fallbacks / calls)
    assert layout_fallbacks.flagged(row) is flagged


def test_runs_without_layout_calls_are_not_flagged():
    # e.g. no layout service configured: every request fell back, but no call was made
    for row in ({"strategy": "layout", "layout_calls": 0, "fallbacks": 7},
                {"strategy": "nbv", "layout_calls": 0, "fallbacks": 0},
                {"strategy": "layout_es", "layout_calls": None, "fallbacks": None},   # a crashed run
                {"strategy": "layout", "layout_calls": "", "fallbacks": ""}):         # read back from summary.csv
        assert layout_fallbacks.share(row) is None
        assert not layout_fallbacks.flagged(row)


def test_old_summaries_load_with_their_fallbacks_under_unknown(tmp_path):
    out = str(tmp_path)
    old = episode(out, "layout", 0, 10, 2)
    new = episode(out, "layout", 1, 10, 3, {"layout_timeout": 2, "no_partial_room": 1})
    none = episode(out, "layout", 2, 10, 0)
    rows = {r["episode_dir"]: r for r in summary_table.collect(out)}
    assert rows[old]["fallbacks_by_reason"] == {"unknown": 2}
    assert rows[new]["fallbacks_by_reason"] == {"layout_timeout": 2, "no_partial_room": 1}
    assert rows[none]["fallbacks_by_reason"] == {}
    assert layout_fallbacks.reasons({"termination": "crashed", "fallbacks": None}) == {}
    assert layout_fallbacks.reasons_text(rows[new]["fallbacks_by_reason"]) == "layout_timeout 2, no_partial_room 1"


def test_report_flags_the_runs_above_five_percent_at_the_top_with_their_reasons(tmp_path):
    out = str(tmp_path)
    above = episode(out, "layout", 0, 19, 1, {"layout_timeout": 1})
    below = episode(out, "layout", 1, 21, 1, {"layout_timeout": 1})
    old = episode(out, "layout_es", 0, 10, 4)
    no_calls = episode(out, "nbv_es", 0, 0, 9, {"no_layout_service": 9})
    nbv = episode(out, "nbv", 0, 0, 0, {})
    text = open(write_report(out, summary_table.collect(out))).read()
    top = top_of(text)
    assert "Layout fallbacks above 5 %** in 2 of 3 runs with layout calls" in top
    assert "- ⚠ `%s`: 1 of 19 layout calls (5.3 %%): layout_timeout 1" % above in top
    assert "- ⚠ `%s`: 4 of 10 layout calls (40.0 %%): unknown 4" % old in top
    assert below not in top and no_calls not in top
    section = text[text.index("## Layout fallbacks"):]
    section = section[:section.index("\n## ")]
    assert "| %s | with L | 19 | 1 | **⚠ 5.3 %%** | layout_timeout 1 |" % above in section
    assert "| %s | with L | 21 | 1 | 4.8 %% | layout_timeout 1 |" % below in section
    assert "| %s | without L + ES | 0 | 9 | — | no_layout_service 9 |" % no_calls in section
    assert nbv not in section


def test_report_without_flagged_runs_has_nothing_at_the_top(tmp_path):
    out = str(tmp_path)
    episode(out, "layout", 0, 40, 2, {"no_partial_room": 2})
    episode(out, "nbv", 0, 0, 0, {})
    text = open(write_report(out, summary_table.collect(out))).read()
    assert "⚠" not in top_of(text) and "## Layout fallbacks" in text
