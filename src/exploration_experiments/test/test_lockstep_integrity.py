"""The report's flag for runs whose lockstep handshake broke (summary.json lockstep.scans_dropped,
lockstep.watchdog_timeouts): listed at the top, kept in the comparisons, old summaries not judged."""

from exploration_experiments.reports import lockstep_integrity
from exploration_experiments.reports import summary_table
from exploration_experiments.reports.experiment_report import write_report
from synthetic_results import episode_with, report_top


def episode(out, seed, lockstep):
    # no layout calls: the layout-fallback flag stays out of the way
    update = {"layout_calls": 0, "fallbacks": 0}
    if lockstep is not None:
        update["lockstep"] = lockstep
    return episode_with(out, "nearest", seed, update, drop=("lockstep",))


top_of = report_top


def test_counts_and_verdicts():
    assert lockstep_integrity.counts({}) is None
    assert lockstep_integrity.counts({"lockstep": {"scans_dropped": 15, "watchdog_timeouts": 0}}) == (15, 0)
    assert lockstep_integrity.broken({"lockstep_scans_dropped": 15, "lockstep_watchdog_timeouts": 0})
    assert lockstep_integrity.broken({"lockstep_scans_dropped": 0, "lockstep_watchdog_timeouts": 1})
    assert not lockstep_integrity.broken({"lockstep_scans_dropped": 0, "lockstep_watchdog_timeouts": 0})
    assert not lockstep_integrity.broken({"lockstep_scans_dropped": None, "lockstep_watchdog_timeouts": None})


def test_report_lists_broken_runs_at_the_top_and_keeps_them(tmp_path):
    out = str(tmp_path)
    lost = episode(out, 0, {"scans_dropped": 15, "watchdog_timeouts": 0})
    stalled = episode(out, 1, {"scans_dropped": 0, "watchdog_timeouts": 2})
    clean = episode(out, 2, {"scans_dropped": 0, "watchdog_timeouts": 0})
    free_running = episode(out, 3, None)
    rows = summary_table.collect(out)
    assert len(rows) == 4  # none dropped from the comparisons
    text = open(write_report(out, rows)).read()
    top = top_of(text)
    assert "Lockstep broken** in 2 of 4 runs" in top
    assert "`%s`: 15 scans dropped, 0 watchdog expiries" % lost in top
    assert "`%s`: 0 scans dropped, 2 watchdog expiries" % stalled in top
    assert clean not in top and free_running not in top


def test_no_flag_without_broken_runs(tmp_path):
    out = str(tmp_path)
    episode(out, 0, {"scans_dropped": 0, "watchdog_timeouts": 0})
    episode(out, 1, None)
    text = open(write_report(out, summary_table.collect(out))).read()
    assert "Lockstep broken" not in text
