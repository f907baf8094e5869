"""Aggregation of every episode's summary.json into DIR/summary.csv (one row per episode)."""
import csv
import glob
import os

from partial_map import episode_results as results

COLUMNS = ("world", "strategy", "alpha", "seed", "termination", "sim_time_s", "distance_m", "explored_pct",
           "goals_selected", "goals_failed", "goal_failure_ratio", "time_to_90_s", "time_to_95_s",
           "time_to_99_s", "layout_calls", "layout_latency_p50_ms", "layout_latency_p95_ms",
           "layout_latency_max_ms", "fallbacks", "wall_time_s", "crash_reason", "episode_dir",
           "slam_mean_error_m", "slam_max_error_m", "map_aligned_within_1_cell", "goals_repeated")


def episode_dirs(out_dir):
    pattern = os.path.join(out_dir, "episodes", "*", "*", "a*", "s*", results.SUMMARY_FILE)
    return sorted(os.path.dirname(path) for path in glob.glob(pattern))


def flatten(summary, episode_dir, out_dir):
    to_pct = summary.get("time_to_pct") or {}
    latency = summary.get("layout_latency_ms") or {}
    row = {key: summary.get(key) for key in COLUMNS}
    for threshold in results.PCT_THRESHOLDS:
        row["time_to_%s_s" % threshold] = to_pct.get(threshold)
    for stat in ("p50", "p95", "max"):
        row["layout_latency_%s_ms" % stat] = latency.get(stat)
    row["episode_dir"] = os.path.relpath(episode_dir, out_dir)
    localization = summary.get("localization") or {}
    row["slam_mean_error_m"] = localization.get("mean_error_m")
    row["slam_max_error_m"] = localization.get("max_error_m")
    row["map_aligned_within_1_cell"] = (summary.get("map_alignment") or {}).get("within_1_cell")
    return row


def collect(out_dir):
    """Rows for every readable summary under DIR/episodes, sorted by world, strategy, alpha, seed."""
    rows = []
    for folder in episode_dirs(out_dir):
        summary = results.read_summary(folder)
        if summary is not None:
            rows.append(flatten(summary, folder, out_dir))
    rows.sort(key=lambda r: (str(r["world"]), str(r["strategy"]), float(r["alpha"] or 0), int(r["seed"] or 0)))
    return rows


def write_csv(rows, path):
    with open(path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=COLUMNS, extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            writer.writerow({key: ("" if row.get(key) is None else row.get(key)) for key in COLUMNS})
