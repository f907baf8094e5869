"""Synthetic episode folders (summary.json + timeseries.csv) for the aggregation, statistics and report tests."""
import os

from exploration_experiments.episodes import episode_results as results
from exploration_experiments.episodes.episode_matrix import Episode


def write_episode(out_dir, world, strategy, alpha, seed, total_time, total_distance, selected=10, failed=2,
                  termination="no_frontiers", final_pct=100.0, steps=20):
    episode = Episode(world, "/w/%s.world" % world, strategy, alpha, seed)
    folder = episode.directory(out_dir)
    os.makedirs(folder, exist_ok=True)
    rows = []
    for step in range(steps + 1):
        f = step / steps
        rows.append({"sim_time_s": total_time * f, "distance_m": total_distance * f,
                     "explored_pct": final_pct * (1 - (1 - f) ** 2), "goals_selected": round(selected * f),
                     "goals_failed": round(failed * f)})
    results.write_timeseries(folder, rows)
    summary = {"world": world, "strategy": strategy, "alpha": alpha, "seed": seed, "termination": termination,
               "sim_time_s": total_time, "distance_m": total_distance, "explored_pct": final_pct,
               "goals_selected": selected, "goals_failed": failed,
               "goal_failure_ratio": failed / selected if selected else 0.0,
               "time_to_pct": results.time_to_pct([{"sim_time_s": r["sim_time_s"], "explored_pct": r["explored_pct"]}
                                                   for r in rows]),
               "layout_calls": 0 if strategy == "nbv" else 12,
               "layout_latency_ms": {"p50": 30.0, "p95": 60.0, "max": 80.0}, "fallbacks": 1, "wall_time_s": 5.0}
    if termination == "crashed":
        summary["crash_reason"] = "launch exited with status 1"
    results.write_json_atomic(results.summary_path(folder), summary)
    return folder


def standard_sweep(out_dir, alphas=(0.5,)):
    """Two worlds, three strategies, three seeds; *with L* is exactly 10 % faster, ES 20 %."""
    for world, scale in (("alpha_world", 1.0), ("beta_world", 2.0)):
        for alpha in alphas:
            for seed in range(3):
                base = scale * (1000 + 100 * seed) * (1 + alpha)
                write_episode(out_dir, world, "nbv", alpha, seed, base, base / 10, 10, 4)
                write_episode(out_dir, world, "layout", alpha, seed, base * 0.9, base / 10 * 0.95, 10, 1)
                write_episode(out_dir, world, "layout_es", alpha, seed, base * 0.8, base / 10 * 0.9, 10, 1,
                              termination="early_stop", final_pct=97.0)


def episode_with(out_dir, strategy, seed, update, drop=()):
    """A synthetic run of world `w` whose summary.json gets `update` and loses the keys in `drop`
    (e.g. to write a summary as older code did); returns its folder relative to `out_dir`."""
    import json
    folder = write_episode(out_dir, "w", strategy, 0.5, seed, 1000, 100)
    path = results.summary_path(folder)
    with open(path) as handle:
        summary = json.load(handle)
    for key in drop:
        summary.pop(key, None)
    summary.update(update)
    with open(path, "w") as handle:
        json.dump(summary, handle)
    return os.path.relpath(folder, out_dir)


def report_top(text):
    """A report before its first section: where the flagged runs are listed."""
    return text[:text.index("## How to read this report")]
