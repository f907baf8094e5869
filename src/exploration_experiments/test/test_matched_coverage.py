"""The matched-coverage comparison (doc/matched_coverage.md) on hand-made episode folders whose
answers are computed by hand: time / distance to each level, censored and never-reached runs kept
in their pairs, comparison.csv, the early-stop score and stopping by hand."""
import csv
import json
import math
import os

import numpy as np
import pytest
from scipy import stats

from exploration_experiments.reports import coverage_levels, early_stop_score, manual_stop, paired_comparison, summary_table
from exploration_experiments.episodes import episode_results as results
from exploration_experiments.episodes.episode_matrix import Episode
from exploration_experiments.reports.experiment_report import write_report
from exploration_experiments.reports.report_cli import main as report_main

LEVELS = coverage_levels.DEFAULT_LEVELS


def write_run(out_dir, world, strategy, seed, points, termination, goals=None):
    """An episode from (time, distance, explored %) points; the summary says what the last point says."""
    folder = Episode(world, "/w/%s.world" % world, strategy, 0.5, seed).directory(out_dir)
    os.makedirs(folder, exist_ok=True)
    rows = [{"sim_time_s": t, "distance_m": d, "explored_pct": p, "goals_selected": i, "goals_failed": 0}
            for i, (t, d, p) in enumerate(points)]
    results.write_timeseries(folder, rows)
    t, d, p = points[-1]
    summary = {"world": world, "strategy": strategy, "alpha": 0.5, "seed": seed, "termination": termination,
               "sim_time_s": t, "distance_m": d, "explored_pct": p, "goals_selected": 4, "goals_failed": 1,
               "goal_failure_ratio": 0.25, "time_to_pct": results.time_to_pct(rows), "layout_calls": 0,
               "layout_latency_ms": {"p50": None, "p95": None, "max": None}, "fallbacks": 0, "wall_time_s": 1.0}
    results.write_json_atomic(results.summary_path(folder), summary)
    if goals is not None:
        with open(os.path.join(folder, "goals.csv"), "w") as handle:
            handle.write("sim_time_s,x,y,outcome,reason\n" + "".join("%d,0,0,%s,\n" % (i, o) for i, o in enumerate(goals)))
    return folder


# nbv reaches every level; layout is cut by the time limit at 96 %; layout_es stops early at 97 %.
FULL = [(0, 0, 5.0), (100, 50, 80.0), (200, 90, 90.0), (300, 120, 95.0), (400, 150, 98.0), (500, 170, 99.0),
        (600, 200, 99.5)]
CUT = [(0, 0, 5.0), (150, 60, 80.0), (250, 100, 90.0), (400, 160, 95.0), (700, 260, 96.0)]
EARLY = [(0, 0, 5.0), (80, 40, 80.0), (180, 80, 90.0), (240, 100, 95.0), (260, 110, 97.0)]


@pytest.fixture
def sweep(tmp_path):
    out = str(tmp_path)
    write_run(out, "w", "nbv", 0, FULL, "no_frontiers",
              goals=["preempted", "preempted", "succeeded", "failed"])
    write_run(out, "w", "layout", 0, CUT, "time_limit")
    write_run(out, "w", "layout_es", 0, EARLY, "early_stop")
    return out


def test_level_columns_reached_end_and_censored_are_computed_by_hand(sweep):
    rows = {r["strategy"]: r for r in summary_table.collect(sweep)}
    nbv, cut, es = rows["nbv"], rows["layout"], rows["layout_es"]
    assert [nbv["time_to_%d" % l] for l in LEVELS] == [100, 200, 300, 400, 500]
    assert [nbv["distance_to_%d" % l] for l in LEVELS] == [50, 90, 120, 150, 170]
    assert [cut["time_to_%d" % l] for l in LEVELS] == [150, 250, 400, None, None]
    assert [es["time_to_%d" % l] for l in LEVELS] == [80, 180, 240, None, None]
    assert (nbv["reached_end"], nbv["censored"]) == (1, 0)
    assert (cut["reached_end"], cut["censored"]) == (0, 1)
    assert (es["reached_end"], es["censored"]) == (1, 0)
    # goals.csv counts: 2 preempted, 1 succeeded; failed (1) from the summary.
    assert (nbv["goals_preempted"], nbv["goals_succeeded"], nbv["goals_ended"]) == (2, 1, 2)
    assert nbv["goal_failure_ratio_ended"] == 0.5 and nbv["goal_failure_ratio"] == 0.25


def test_summary_csv_keeps_every_existing_column_and_adds_the_new_ones(sweep):
    path = os.path.join(sweep, "summary.csv")
    summary_table.write_csv(summary_table.collect(sweep), path)
    header = next(csv.reader(open(path)))
    assert tuple(header[:len(summary_table.BASE_COLUMNS)]) == summary_table.BASE_COLUMNS
    for name in ("time_to_80", "distance_to_80", "time_to_99", "distance_to_99", "reached_end", "censored",
                 "goals_preempted", "goal_failure_ratio_ended"):
        assert name in header
    table = {r["strategy"]: r for r in csv.DictReader(open(path))}
    assert table["layout"]["time_to_98"] == "" and table["layout"]["censored"] == "1"


def test_observations_tell_censored_from_never(sweep):
    rows = {r["strategy"]: r for r in summary_table.collect(sweep)}
    assert coverage_levels.observe(rows["layout"], "time", 98) == coverage_levels.Observation(700, "censored")
    assert coverage_levels.observe(rows["layout"], "distance", 99) == coverage_levels.Observation(260, "censored")
    assert coverage_levels.observe(rows["layout_es"], "time", 98).kind == "never"
    assert math.isinf(coverage_levels.observe(rows["layout_es"], "time", 98).value)
    assert coverage_levels.observe(rows["nbv"], "time", 95) == coverage_levels.Observation(300, "exact")


def test_pairs_with_a_censored_or_never_side_are_kept(sweep):
    rows = summary_table.collect(sweep)
    items = {(c.world, c.level, c.measure, c.strategy_a, c.strategy_b): c
             for c in paired_comparison.comparisons(rows, LEVELS)}
    at_95 = items[("w", 95.0, "time", "layout", "nbv")]
    assert at_95.pairs == 1 and at_95.median_ratio == pytest.approx(400 / 300) and at_95.censored_a == 0
    cut_98 = items[("w", 98.0, "time", "layout", "nbv")]       # cut at 700 s: 700 / 400, a lower bound
    assert cut_98.pairs == 1 and cut_98.censored_a == 1 and cut_98.median_ratio == pytest.approx(700 / 400)
    never_98 = items[("w", 98.0, "time", "layout_es", "nbv")]  # stopped at 97 %: never, loses the pair
    assert never_98.pairs == 1 and never_98.never_a == 1 and math.isinf(never_98.median_ratio)
    assert never_98.a_faster == 0
    es_vs_cut = items[("w", 99.0, "distance", "layout_es", "layout")]
    assert (es_vs_cut.never_a, es_vs_cut.censored_b) == (1, 1)
    pooled = items[("all", 90.0, "time", "layout_es", "nbv")]
    assert pooled.pairs == 1 and pooled.median_ratio == pytest.approx(180 / 200)
    assert {c.strategy_b for c in items.values() if c.strategy_a == "layout_es"} == {"nbv", "layout"}


def test_comparison_csv_has_the_spec_columns_and_hand_values(sweep):
    rows = summary_table.collect(sweep)
    write_report(sweep, rows)
    table = list(csv.DictReader(open(os.path.join(sweep, "comparison.csv"))))
    for name in ("world", "level", "strategy_a", "strategy_b", "pairs", "censored_a", "censored_b", "median_ratio",
                 "mean_ratio", "ci_low", "ci_high", "p_value", "test"):
        assert name in table[0]
    row = next(r for r in table if (r["world"], r["level"], r["measure"], r["strategy_a"], r["strategy_b"]) ==
               ("w", "98", "time", "layout", "nbv"))
    assert (row["pairs"], row["censored_a"], row["censored_b"]) == ("1", "1", "0")
    assert float(row["median_ratio"]) == pytest.approx(1.75)
    never = next(r for r in table if (r["world"], r["level"], r["measure"], r["strategy_a"], r["strategy_b"]) ==
                 ("all", "99", "time", "layout_es", "nbv"))
    assert never["median_ratio"] == "inf" and never["never_a"] == "1"


def test_signed_rank_p_is_exact_and_agrees_with_scipy_without_ties():
    rng = np.random.default_rng(3)
    for n in (3, 6, 10):
        d = rng.normal(0.4, 1.0, n)
        assert paired_comparison.signed_rank_p(d) == pytest.approx(stats.wilcoxon(d).pvalue)
    assert paired_comparison.signed_rank_p([0.2, 0.3, 0.1]) == pytest.approx(0.25)     # 2 / 2^3
    assert paired_comparison.signed_rank_p([0.0, 0.0]) == 1.0
    # a zero is kept (zsplit): four positive and one zero is not as extreme as five positive
    assert paired_comparison.signed_rank_p([0.0, 1, 2, 3, 4]) > paired_comparison.signed_rank_p([5, 1, 2, 3, 4])


def test_infinite_ratios_rank_beyond_every_finite_one():
    ratios = [math.inf, 2.0, 1.5, 1.2, 1.1]
    assert paired_comparison.wilcoxon_p(ratios) == pytest.approx(paired_comparison.wilcoxon_p([9.0, 2.0, 1.5, 1.2, 1.1]))
    low, high = paired_comparison.bootstrap_median_ci(ratios)
    assert 1.1 <= low <= high <= math.inf


def test_early_stop_is_scored_against_the_coverage_it_reached(sweep):
    rows = summary_table.collect(sweep)
    series = {r["episode_dir"]: results.read_timeseries(os.path.join(sweep, r["episode_dir"])) for r in rows}
    scores = {(s.world, s.strategy, s.baseline): s for s in early_stop_score.scores(rows, series, {"w": 200.0})}
    vs_nbv = scores[("w", "layout_es", "nbv")]
    # stopped at 260 s with 97 %; nbv first had >= 97 % at 400 s (98 %)
    assert vs_nbv.median_ratio == pytest.approx(260 / 400) and vs_nbv.stopped_first == 1 and vs_nbv.fired == 1
    assert vs_nbv.mean_missed_pct == pytest.approx(3.0) and vs_nbv.mean_missed_m2 == pytest.approx(6.0)
    vs_cut = scores[("w", "layout_es", "layout")]
    # layout was cut at 96 % (700 s) before reaching 97 %: its end is a lower bound, counted
    assert vs_cut.baseline_censored == 1 and vs_cut.median_ratio == pytest.approx(260 / 700)
    assert ("all", "layout_es", "nbv") in scores


def test_the_es_rule_along_a_with_l_run_is_a_virtual_stop(tmp_path):
    out = str(tmp_path)
    write_run(out, "w", "nbv", 0, FULL, "no_frontiers")
    layout = write_run(out, "w", "layout", 0, FULL, "no_frontiers")
    path = results.summary_path(layout)
    summary = json.load(open(path))
    summary["layout_early_stop_first"] = {"sim_time_s": 450.0, "distance_m": 160.0, "explored_pct": 98.5}
    json.dump(summary, open(path, "w"))
    rows = summary_table.collect(out)
    series = {r["episode_dir"]: results.read_timeseries(os.path.join(out, r["episode_dir"])) for r in rows}
    virtual = next(s for s in early_stop_score.scores(rows, series) if s.strategy == "layout (ES rule)"
                   and s.world == "w")
    assert virtual.baseline == "nbv" and virtual.median_ratio == pytest.approx(450 / 500)
    assert virtual.median_own_end_ratio == pytest.approx(450 / 600)
    text = open(write_report(out, rows)).read()
    assert "with L (ES rule)" in text and "not recorded" not in text


def test_stopping_by_hand_saves_what_the_tail_costs(sweep):
    items = {(m.strategy, m.level): m for m in manual_stop.manual_stops(summary_table.collect(sweep))}
    nbv90 = items[("nbv", 90.0)]
    assert nbv90.mean_saving_own == pytest.approx(1 - 200 / 600) and nbv90.unreached == 0
    cut95 = items[("layout", 95.0)]
    assert cut95.censored == 1 and cut95.mean_saving_own == pytest.approx(1 - 400 / 700)
    assert cut95.mean_saving_vs_nbv == pytest.approx(1 - 400 / 600)


def test_report_leads_with_matched_coverage_and_flags_lower_bounds(sweep):
    text = open(write_report(sweep, summary_table.collect(sweep))).read()
    assert text.index("## Matched-coverage comparison") < text.index("## Table 6.12 form")
    assert "| with L vs without L | 98 % | 1 | 0 | 1.75 [1.75, 1.75] |" in text
    assert "≥ 700 ± " not in text and "≥ 700 s" in text            # the time-limited run is in, flagged
    assert "## Early stop at matched coverage" in text and "## Stopping by hand" in text
    assert "## Goal failures under both definitions" in text
    for name in ("w_a0.5_explored_vs_time.png", "w_a0.5_explored_vs_distance.png", "time_to_95_a0.5.png",
                 "time_to_99_a0.5.png"):
        figure = os.path.join(sweep, "figures", name)
        assert open(figure, "rb").read(8) == b"\x89PNG\r\n\x1a\n" and "figures/" + name in text


def test_report_command_regenerates_every_file_from_the_episodes(sweep, capsys):
    assert report_main([sweep, "--levels", "90,99"]) == 0
    header = next(csv.reader(open(os.path.join(sweep, "summary.csv"))))
    assert "time_to_90" in header and "time_to_80" not in header
    levels = {r["level"] for r in csv.DictReader(open(os.path.join(sweep, "comparison.csv")))}
    assert levels == {"90", "99"}
    assert "Command: `report " in open(os.path.join(sweep, "report.md")).read()
    assert report_main([sweep, "--levels", "120"]) == 2
    assert report_main([os.path.join(sweep, "nothing")]) == 2
    assert "no episodes/ folder" in capsys.readouterr().err


def test_levels_are_parsed_and_checked():
    assert coverage_levels.parse_levels("99, 80,95") == (80.0, 95.0, 99.0)
    for bad in ("", "abc", "0", "101"):
        with pytest.raises(ValueError):
            coverage_levels.parse_levels(bad)
