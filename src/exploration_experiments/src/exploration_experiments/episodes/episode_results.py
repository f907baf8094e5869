"""The per-episode result files of doc/interfaces.md: summary.json and timeseries.csv (thesis §6.1.2 measurements)."""
import csv
import json
import math
import os
import tempfile

SUMMARY_KEYS = ("world", "strategy", "alpha", "seed", "termination", "sim_time_s", "distance_m",
                "explored_pct", "goals_selected", "goals_failed", "goal_failure_ratio", "time_to_pct",
                "layout_calls", "layout_latency_ms", "fallbacks", "wall_time_s")
TERMINATIONS = ("no_frontiers", "early_stop", "time_limit", "crashed")
TIMESERIES_COLUMNS = ("sim_time_s", "distance_m", "explored_pct", "goals_selected", "goals_failed")
PCT_THRESHOLDS = ("90", "95", "99")
SUMMARY_FILE = "summary.json"
TIMESERIES_FILE = "timeseries.csv"


def summary_path(episode_dir):
    return os.path.join(episode_dir, SUMMARY_FILE)


def timeseries_path(episode_dir):
    return os.path.join(episode_dir, TIMESERIES_FILE)


def read_summary(episode_dir):
    """The summary as a dict, or None when it is missing, unreadable or lacks a valid termination.

    A half-written file (an interrupted episode) therefore counts as not finished.
    """
    try:
        with open(summary_path(episode_dir)) as handle:
            summary = json.load(handle)
    except (OSError, ValueError):
        return None
    if not isinstance(summary, dict) or summary.get("termination") not in TERMINATIONS:
        return None
    return summary


def write_json_atomic(path, data):
    """Write then rename, so a reader never sees a partial file (resume relies on it)."""
    folder = os.path.dirname(path) or "."
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=".json")
    try:
        with os.fdopen(fd, "w") as handle:
            json.dump(data, handle, indent=2, sort_keys=False, allow_nan=False)
            handle.write("\n")
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def read_timeseries(episode_dir):
    """Rows of timeseries.csv as dicts of floats, sorted by time; malformed rows are skipped."""
    rows = []
    try:
        with open(timeseries_path(episode_dir), newline="") as handle:
            reader = csv.DictReader(handle, skipinitialspace=True)
            for raw in reader:
                try:
                    row = {column: float(raw[column]) for column in TIMESERIES_COLUMNS}
                except (KeyError, TypeError, ValueError):
                    continue
                if all(math.isfinite(value) for value in row.values()):
                    rows.append(row)
    except OSError:
        return []
    rows.sort(key=lambda row: row["sim_time_s"])
    return rows


def write_timeseries(episode_dir, rows):
    with open(timeseries_path(episode_dir), "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(TIMESERIES_COLUMNS)
        for row in rows:
            writer.writerow([row[column] for column in TIMESERIES_COLUMNS])


def time_to_pct(rows):
    """First simulated time at which the explored area reaches 90/95/99 % (None if never)."""
    out = {}
    for threshold in PCT_THRESHOLDS:
        level = float(threshold)
        out[threshold] = next((row["sim_time_s"] for row in rows if row["explored_pct"] >= level), None)
    return out


def crashed_summary(episode, rows, reason, wall_time_s, log_dir):
    """What is known of an episode that died or hung: its identity, the last timeseries row, why."""
    last = rows[-1] if rows else None
    selected = int(last["goals_selected"]) if last else 0
    failed = int(last["goals_failed"]) if last else 0
    summary = {
        "world": episode.world,
        "strategy": episode.strategy,
        "alpha": episode.alpha,
        "seed": episode.seed,
        "termination": "crashed",
        "sim_time_s": last["sim_time_s"] if last else 0.0,
        "distance_m": last["distance_m"] if last else 0.0,
        "explored_pct": last["explored_pct"] if last else 0.0,
        "goals_selected": selected,
        "goals_failed": failed,
        "goal_failure_ratio": (failed / selected) if selected else 0.0,
        "time_to_pct": time_to_pct(rows),
        "layout_calls": None,
        "layout_latency_ms": {"p50": None, "p95": None, "max": None},
        "fallbacks": None,
        "wall_time_s": round(wall_time_s, 3),
        "crash_reason": reason,
        "log_dir": log_dir,
    }
    return summary


def finalize_summary(episode, summary, wall_time_s, log_dir):
    """Complete the navigator's summary with what only the runner knows (identity, whole-episode wall time).

    The episode's own identity wins over what the launch wrote, so results stay keyed as requested.
    """
    summary = dict(summary)
    summary["world"] = episode.world
    summary["strategy"] = episode.strategy
    summary["alpha"] = episode.alpha
    summary["seed"] = episode.seed
    summary["wall_time_s"] = round(wall_time_s, 3)
    summary.setdefault("log_dir", log_dir)
    missing = [key for key in SUMMARY_KEYS if key not in summary]
    if missing:
        summary["missing_keys"] = missing
    return summary
