"""Aggregation into summary.csv, mean ± std, gains with significance tests, and the Markdown + PNG report."""
import csv
import json
import os

import numpy as np
import pytest
from scipy import stats

from exploration_experiments.reports import strategy_comparison as comparison
from exploration_experiments.reports import summary_table
from exploration_experiments.reports.experiment_report import write_report
from exploration_experiments.reports.report_figures import median_curve
from synthetic_results import standard_sweep, write_episode


def test_summary_csv_has_one_flat_row_per_episode(tmp_path):
    out = str(tmp_path)
    standard_sweep(out)
    write_episode(out, "alpha_world", "nearest", 0.5, 0, 1500, 150, termination="crashed", final_pct=40.0)
    rows = summary_table.collect(out)
    assert len(rows) == 19
    summary_table.write_csv(rows, os.path.join(out, "summary.csv"))
    with open(os.path.join(out, "summary.csv")) as handle:
        table = list(csv.DictReader(handle))
    assert tuple(table[0].keys()) == summary_table.COLUMNS
    assert summary_table.COLUMNS[:len(summary_table.BASE_COLUMNS)] == summary_table.BASE_COLUMNS
    crashed = [r for r in table if r["termination"] == "crashed"]
    assert len(crashed) == 1 and crashed[0]["crash_reason"].startswith("launch exited")
    first = next(r for r in table if r["world"] == "alpha_world" and r["strategy"] == "nbv" and r["seed"] == "0")
    assert float(first["sim_time_s"]) == 1500.0 and float(first["layout_latency_p95_ms"]) == 60.0
    assert float(first["time_to_90_s"]) == pytest.approx(1500 * 0.7, abs=1500 / 20)


def test_gains_match_hand_computed_values_and_scipy(tmp_path):
    out = str(tmp_path)
    standard_sweep(out)
    cells = comparison.cell_stats(summary_table.collect(out))
    base = cells[("alpha_world", "nbv", 0.5)]
    times = [1500.0, 1650.0, 1800.0]
    assert base.mean["sim_time_s"] == pytest.approx(np.mean(times))
    assert base.std["sim_time_s"] == pytest.approx(np.std(times, ddof=1))
    gains = comparison.world_gains(cells)
    g = gains[("alpha_world", 0.5, "layout")]
    assert g["sim_time_s"].gain_pct == pytest.approx(10.0)
    assert g["distance_m"].gain_pct == pytest.approx(5.0)
    assert g["goal_failure_ratio"].gain_pct == pytest.approx(30.0)      # 40 % -> 10 %: 30 points
    assert g["sim_time_s"].pairs == 3
    assert g["sim_time_s"].wilcoxon_p == pytest.approx(0.25)           # 3 pairs, all one sign: 2/2^3
    welch = stats.ttest_ind(times, [t * 0.9 for t in times], equal_var=False).pvalue
    assert g["sim_time_s"].welch_p == pytest.approx(welch)
    es = gains[("beta_world", 0.5, "layout_es")]
    assert es["sim_time_s"].gain_pct == pytest.approx(20.0)
    overall = comparison.overall(cells, gains, "layout_es", 0.5)
    assert overall.worlds == 2 and overall.mean_gain_pct == pytest.approx(20.0) and overall.pairs == 6
    assert overall.wilcoxon_p == pytest.approx(2 / 2 ** 6)              # six pairs, all one sign: exact


def test_time_limited_runs_enter_at_the_limit_and_crashed_runs_are_counted(tmp_path):
    out = str(tmp_path)
    write_episode(out, "w", "nbv", 0.5, 0, 100, 10)
    write_episode(out, "w", "nbv", 0.5, 1, 300, 30)
    write_episode(out, "w", "nbv", 0.5, 2, 9000, 900, termination="time_limit", final_pct=80.0)
    write_episode(out, "w", "nbv", 0.5, 3, 50, 5, termination="crashed", final_pct=10.0)
    cell = comparison.cell_stats(summary_table.collect(out))[("w", "nbv", 0.5)]
    assert (cell.runs, cell.completed, cell.time_limit, cell.crashed) == (4, 2, 1, 1)
    assert cell.lower_bounds == 1 and sorted(cell.by_seed) == [0, 1, 2]
    assert cell.mean["sim_time_s"] == pytest.approx((100 + 300 + 9000) / 3)


def test_unpaired_seeds_use_only_common_seeds_for_wilcoxon(tmp_path):
    out = str(tmp_path)
    for seed, t in enumerate([100, 120, 140, 160]):
        write_episode(out, "w", "nbv", 0.5, seed, t, 10)
    for seed, t in [(0, 90), (1, 100)]:
        write_episode(out, "w", "layout", 0.5, seed, t, 10)
    gains = comparison.world_gains(comparison.cell_stats(summary_table.collect(out)))
    assert gains[("w", 0.5, "layout")]["sim_time_s"].pairs == 2


def test_median_curve_holds_final_values_and_takes_the_median_of_unexplored():
    runs = [[{"sim_time_s": 0, "explored_pct": 0}, {"sim_time_s": 10, "explored_pct": 100}],
            [{"sim_time_s": 0, "explored_pct": 0}, {"sim_time_s": 20, "explored_pct": 50}],
            [{"sim_time_s": 0, "explored_pct": 10}, {"sim_time_s": 5, "explored_pct": 60}]]
    grid, median = median_curve(runs, "sim_time_s", 20.0, points=5)
    assert list(grid) == [0, 5, 10, 15, 20]
    # last row at or before each x, held after the end; 100 % explored sits on the log axis' floor
    assert median == pytest.approx([100, 100, 40, 40, 40])


def test_report_has_tables_figures_oracle_ratio_and_alpha_sweep(tmp_path):
    out = str(tmp_path)
    standard_sweep(out, alphas=(0.3, 0.5))
    write_episode(out, "alpha_world", "nbv", 0.5, 7, 500, 50, termination="crashed", final_pct=30.0)
    rows = summary_table.collect(out)
    oracle = {"alpha_world": {"viewpoints": 7, "seen_pct": 100.0, "length_m": 60.0, "time_s": 120.0}}
    path = write_report(out, rows, oracles=oracle, header_lines=["Command: `experiment ...`", ""])
    text = open(path).read()
    assert "## Table 6.12 form (α = 0.5)" in text and "## α sweep" in text
    assert "| alpha_world | 10 |" not in text
    # alpha_world α=0.5 without L: completed mean (1500+1650+1800)/3 = 1650 s; with L 10 % faster.
    assert "1650 ± 150 s" in text and "10.0%" in text
    assert "| alpha_world | 7 | 100.0 | 60 m | 120 s |" in text
    assert "13.75" in text                                   # 1650 / 120: without L ratio at α = 0.5
    assert "alpha_world/nbv/a0.5/s7" in text and "launch exited" in text
    for name in ("alpha_world_a0.5_explored_vs_time.png", "beta_world_a0.3_explored_vs_distance.png",
                 "time_per_world_a0.5.png", "alpha_world_alpha.png"):
        figure = os.path.join(out, "figures", name)
        assert open(figure, "rb").read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(figure) > 5000
        assert "figures/" + name in text


def test_report_groups_goal_failures_by_reason_and_shows_the_slam_error(tmp_path):
    out = str(tmp_path)
    nbv = write_episode(out, "alpha_world", "nbv", 0.5, 0, 1000, 100)
    layout = write_episode(out, "alpha_world", "layout", 0.5, 0, 900, 90)
    with open(os.path.join(nbv, "goals.csv"), "w") as handle:
        handle.write("sim_time_s,x,y,outcome,reason\n"
                     '1.0,0,0,failed,"ABORTED: goal (1.00, 2.00) is inside a known obstacle and no free cell lies '
                     'within 0.20 m of it"\n'
                     '2.0,0,0,failed,"ABORTED: goal (1.00, 2.00) is closer to an obstacle than the robot radius '
                     'and no free cell lies within 0.20 m of it"\n'
                     '3.0,0,0,failed,"ABORTED: goal (3.00, 2.00) is inside a known obstacle and no free cell '
                     'lies within 0.20 m of it"\n'
                     "4.0,0,0,succeeded,\n")
    with open(os.path.join(layout, "goals.csv"), "w") as handle:   # before the reason column existed
        handle.write("sim_time_s,x,y,outcome\n5.0,0,0,failed\n")
    for folder, mean, worst in ((nbv, 0.04, 0.2), (layout, 0.06, 0.3)):
        path = os.path.join(folder, "summary.json")
        summary = json.load(open(path))
        summary["localization"] = {"samples": 10, "mean_error_m": mean, "rms_error_m": mean, "max_error_m": worst,
                                   "final_error_m": 0.0, "max_yaw_error_rad": 0.01}
        if folder == nbv:
            summary["map_alignment"] = {"occupied_cells": 100, "within_1_cell": 0.943, "within_2_cells": 0.99}
        json.dump(summary, open(path, "w"))
    rows = summary_table.collect(out)
    assert {r["strategy"]: r["slam_max_error_m"] for r in rows} == {"nbv": 0.2, "layout": 0.3}
    text = open(write_report(out, rows)).read()
    assert "## Why goals failed" in text
    assert "| goal became a wall | 2 | 0 |" in text
    assert "| goal next to a wall | 1 | 0 |" in text
    assert "| not recorded | 0 | 1 |" in text
    assert "## SLAM pose error and map alignment" in text
    assert "| alpha_world | without L | 1 | 0.040 | 0.200 | 94.3 % |" in text
    assert "| alpha_world | with L | 1 | 0.060 | 0.300 | — |" in text


def test_failure_reasons_are_categorized_and_unknown_texts_kept():
    from exploration_experiments.reports.goal_failures import categorize
    assert categorize("ABORTED: no progress: the robot moved less than 0.10 m in 30.0 s") == "no progress"
    assert categorize("ABORTED: no path from (0.00, 0.00) to (1.00, 1.00): ...") == "no path"
    assert categorize("navigator: not reached within the goal timeout") == "navigator timeout"
    assert categorize("") == "not recorded"
    assert categorize("LOST: something new") == "other: something new"


def test_default_contrasts_pair_every_strategy_with_the_baselines_and_room_first_with_its_gain():
    from exploration_experiments.reports.paired_comparison import default_contrasts
    assert default_contrasts(["nbv", "nearest", "layout", "layout_es"]) == [
        ("layout", "nbv"), ("layout_es", "nbv"), ("layout_es", "layout"), ("nbv", "nearest"),
        ("layout", "nearest"), ("layout_es", "nearest")]
    # Without nbv and nearest in the folder, the two layout strategies beyond the thesis are still compared.
    assert default_contrasts(["layout_gain", "layout_room_first"]) == [("layout_room_first", "layout_gain")]
    assert default_contrasts(["nbv"]) == []
