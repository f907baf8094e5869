"""The committed results/ tree agrees with its raw files: summary.csv's coverage-level columns and
every comparison.csv row are recomputed here from each episode's summary.json and timeseries.csv,
with the csv module only (independently of exploration_experiments' report code), and the tree stays small."""
import csv
import glob
import json
import math
import os
import statistics
import subprocess

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
RESULTS = os.path.join(ROOT, "results")
FOLDERS = sorted(os.path.dirname(p) for p in glob.glob(os.path.join(RESULTS, "**", "comparison.csv"), recursive=True))
# A sweep folder of 20 episodes (summaries, timeseries, goals, figures) is 1-3 MB (60 long lockstep
# episodes: 6 MB; a long lockstep episode without figures ~0.1 MB); the bound keeps a clone small and
# catches snapshots, logs or bags committed by mistake.
MAX_TREE_BYTES = 32 * 1024 * 1024


def episodes(folder):
    out = {}
    for path in glob.glob(os.path.join(folder, "episodes", "*", "*", "a*", "s*", "summary.json")):
        summary = json.load(open(path))
        with open(os.path.join(os.path.dirname(path), "timeseries.csv"), newline="") as handle:
            rows = [(float(r["sim_time_s"]), float(r["distance_m"]), float(r["explored_pct"]))
                    for r in csv.DictReader(handle)]
        rows.sort()
        out[(summary["world"], summary["strategy"], float(summary["alpha"]), int(summary["seed"]))] = (summary, rows)
    return out


def time_to(summary, rows, level, measure):
    """(value, kind): first row at or above the level; else the end (cut) or inf (ended below)."""
    column = 0 if measure == "time" else 1
    for row in rows:
        if row[2] >= level:
            return row[column], "exact"
    if summary["termination"] in ("no_frontiers", "early_stop"):
        return math.inf, "never"
    return float(summary["sim_time_s"] if measure == "time" else summary["distance_m"]), "censored"


def ratio(a, b):
    if math.isinf(a) and math.isinf(b):
        return 1.0
    if math.isinf(a):
        return math.inf
    if math.isinf(b):
        return 0.0
    return a / b if b > 0 else (1.0 if a <= 0 else math.inf)


def test_there_are_committed_reports():
    assert len(FOLDERS) >= 4, FOLDERS


@pytest.mark.parametrize("folder", FOLDERS, ids=[os.path.relpath(f, RESULTS) for f in FOLDERS])
def test_summary_csv_levels_match_the_timeseries(folder):
    runs = episodes(folder)
    table = list(csv.DictReader(open(os.path.join(folder, "summary.csv"))))
    assert len(table) == len(runs)
    for row in table:
        summary, rows = runs[(row["world"], row["strategy"], float(row["alpha"]), int(row["seed"]))]
        for level in (80, 90, 95, 98, 99):
            value, kind = time_to(summary, rows, level, "time")
            expected = "" if kind != "exact" else value
            assert (row["time_to_%d" % level] == "") == (expected == "")
            if expected != "":
                assert float(row["time_to_%d" % level]) == pytest.approx(expected)
        assert row["censored"] == str(int(summary["termination"] in ("time_limit", "crashed")))


@pytest.mark.parametrize("folder", FOLDERS, ids=[os.path.relpath(f, RESULTS) for f in FOLDERS])
def test_comparison_csv_matches_a_recomputation(folder):
    runs = episodes(folder)
    rows = list(csv.DictReader(open(os.path.join(folder, "comparison.csv"))))
    assert rows or len({key[1] for key in runs}) == 1      # one strategy: nothing to compare
    for row in rows:
        alpha, level, measure = float(row["alpha"]), float(row["level"]), row["measure"]
        pairs = []
        for (world, strategy, a, seed), (summary, series) in runs.items():
            if strategy != row["strategy_a"] or a != alpha or row["world"] not in ("all", world):
                continue
            other = runs.get((world, row["strategy_b"], a, seed))
            if other is not None:
                pairs.append((time_to(summary, series, level, measure), time_to(other[0], other[1], level, measure)))
        assert int(row["pairs"]) == len(pairs), row
        assert int(row["censored_a"]) == sum(p[0][1] == "censored" for p in pairs)
        assert int(row["censored_b"]) == sum(p[1][1] == "censored" for p in pairs)
        assert int(row["never_a"]) == sum(p[0][1] == "never" for p in pairs)
        assert int(row["never_b"]) == sum(p[1][1] == "never" for p in pairs)
        ratios = [ratio(p[0][0], p[1][0]) for p in pairs]
        assert int(row["a_faster"]) == sum(r < 1 for r in ratios)
        median = statistics.median(ratios)
        if math.isinf(median):
            assert row["median_ratio"] == "inf"
        else:
            assert float(row["median_ratio"]) == pytest.approx(median, rel=1e-5), row
        assert row["ci_low"] == "inf" or row["ci_high"] == "inf" or float(row["ci_low"]) <= float(row["ci_high"])


def tracked_files():
    """results/ files in git (the tree users clone); the working tree's when git is not there."""
    try:
        done = subprocess.run(["git", "-C", ROOT, "ls-files", "results"], capture_output=True, text=True, timeout=30)
        if done.returncode == 0 and done.stdout.strip():
            return [os.path.join(ROOT, p) for p in done.stdout.split("\n") if p]
    except (OSError, subprocess.SubprocessError):
        pass
    ignored = (os.path.join(RESULTS, "explore_demo"), os.path.join(RESULTS, "tmp"))
    return [os.path.join(d, f) for d, _, files in os.walk(RESULTS) if not d.startswith(ignored) for f in files]


def test_results_tree_is_small_and_holds_no_layout_snapshots():
    files = [f for f in tracked_files() if os.path.isfile(f)]
    total = sum(os.path.getsize(f) for f in files)
    assert total < MAX_TREE_BYTES, "results/ holds %.1f MB" % (total / 1e6)
    assert not [f for f in files if "%ssnapshots%s" % (os.sep, os.sep) in f]
