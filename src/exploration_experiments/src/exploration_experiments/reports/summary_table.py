"""Aggregation of every episode's summary.json (and its timeseries.csv and goals.csv) into
DIR/summary.csv, one row per episode: the doc/interfaces.md keys flattened, then the matched-coverage columns
of doc/interfaces.md (time and distance to each coverage level, reached_end, censored) and the goal counts
under both failure-ratio definitions (doc/matched_coverage.md)."""
import csv
import glob
import os

from exploration_experiments.reports import coverage_levels
from exploration_experiments.episodes import episode_results as results
from exploration_experiments.reports import goal_outcomes
from exploration_experiments.reports import layout_fallbacks
from exploration_experiments.reports import lockstep_integrity

BASE_COLUMNS = ("world", "strategy", "alpha", "seed", "termination", "sim_time_s", "distance_m", "explored_pct",
           "goals_selected", "goals_failed", "goal_failure_ratio", "time_to_90_s", "time_to_95_s",
           "time_to_99_s", "layout_calls", "layout_latency_p50_ms", "layout_latency_p95_ms",
           "layout_latency_max_ms", "fallbacks", "wall_time_s", "crash_reason", "episode_dir",
           "slam_mean_error_m", "slam_max_error_m", "map_aligned_within_1_cell", "goals_repeated")
TAIL_COLUMNS = ("reached_end", "censored", "goals_preempted", "goals_succeeded", "goals_ended",
                "goal_failure_ratio_ended")


def columns(levels=coverage_levels.DEFAULT_LEVELS):
    """Every existing column first (scripts read them by name), then the level and goal columns."""
    return BASE_COLUMNS + coverage_levels.level_columns(levels) + TAIL_COLUMNS


COLUMNS = columns()


def episode_dirs(out_dir):
    pattern = os.path.join(out_dir, "episodes", "*", "*", "a*", "s*", results.SUMMARY_FILE)
    return sorted(os.path.dirname(path) for path in glob.glob(pattern))


def flatten(summary, episode_dir, out_dir, levels=coverage_levels.DEFAULT_LEVELS):
    to_pct = summary.get("time_to_pct") or {}
    latency = summary.get("layout_latency_ms") or {}
    row = {key: summary.get(key) for key in BASE_COLUMNS}
    for threshold in results.PCT_THRESHOLDS:
        row["time_to_%s_s" % threshold] = to_pct.get(threshold)
    for stat in ("p50", "p95", "max"):
        row["layout_latency_%s_ms" % stat] = latency.get(stat)
    row["episode_dir"] = os.path.relpath(episode_dir, out_dir)
    localization = summary.get("localization") or {}
    row["slam_mean_error_m"] = localization.get("mean_error_m")
    row["slam_max_error_m"] = localization.get("max_error_m")
    row["map_aligned_within_1_cell"] = (summary.get("map_alignment") or {}).get("within_1_cell")
    row.update(coverage_levels.run_levels(results.read_timeseries(episode_dir), levels))
    row["reached_end"] = int(coverage_levels.reached_end(summary.get("termination")))
    row["censored"] = int(coverage_levels.censored(summary.get("termination")))
    row.update(goal_outcomes.counts(summary, episode_dir))
    row["layout_early_stop_first"] = summary.get("layout_early_stop_first")
    row["fallbacks_by_reason"] = layout_fallbacks.reasons(summary)  # for the report, not a summary.csv column
    lockstep = lockstep_integrity.counts(summary)  # for the report, not summary.csv columns
    row["lockstep_scans_dropped"], row["lockstep_watchdog_timeouts"] = lockstep if lockstep else (None, None)
    return row


def collect(out_dir, levels=coverage_levels.DEFAULT_LEVELS):
    """Rows for every readable summary under DIR/episodes, sorted by world, strategy, alpha, seed."""
    rows = []
    for folder in episode_dirs(out_dir):
        summary = results.read_summary(folder)
        if summary is not None:
            rows.append(flatten(summary, folder, out_dir, levels))
    rows.sort(key=lambda r: (str(r["world"]), str(r["strategy"]), float(r["alpha"] or 0), int(r["seed"] or 0)))
    return rows


def write_csv(rows, path, levels=coverage_levels.DEFAULT_LEVELS):
    names = columns(levels)
    with open(path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=names, extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            writer.writerow({key: ("" if row.get(key) is None else row.get(key)) for key in names})
