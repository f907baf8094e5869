"""Lockstep makes an episode reproducible on any load (doc/interfaces.md; stage_like_sim README "Lockstep"): the
real stack (launch/explore.launch, sync:=true, real_time_factor:=0, i.e. as fast as the slowest node
allows) runs the same short nbv episode on the bundled `small` world twice, once alone and once beside
busy Python processes on every core, and both give the same summary.json (apart from the wall-time
fields) and the same timeseries.csv, with no scan dropped and no watchdog expiry. About 1-2 minutes on
the 2-core machine."""
import json
import os
import subprocess
import sys

from exploration_experiments.episodes.episode_matrix import Episode
from exploration_experiments.episodes.episode_runner import RunnerConfig, run_episode

WS = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))
WALL_FIELDS = ("wall_time_s", "layout_latency_ms", "log_dir")
HOG = "import time\nwhile True:\n    pass\n"


def _episode(out_dir):
    episode = Episode("small", os.path.join(WS, "worlds", "small", "small.world"), "nbv", 0.5, 0)
    config = RunnerConfig(out_dir=str(out_dir), launch_file=os.path.join(WS, "launch", "explore.launch"),
                          time_limit_s=120, sync=True, wall_timeout_s=150,
                          launch_args=("real_time_factor:=0",))
    summary = run_episode(episode, config)
    folder = episode.directory(str(out_dir))
    with open(os.path.join(folder, "timeseries.csv")) as handle:
        series = handle.read()
    with open(os.path.join(folder, "summary.json")) as handle:
        written = json.load(handle)
    return summary, written, series


def _without_wall_time(summary):
    return {key: value for key, value in summary.items() if key not in WALL_FIELDS}


def test_same_episode_alone_and_under_cpu_load_gives_the_same_results(tmp_path, monkeypatch):
    monkeypatch.delenv("PARTIAL_MAP_EPISODE_COMMAND", raising=False)
    alone, alone_json, alone_series = _episode(tmp_path / "alone")
    assert alone["termination"] == "time_limit", alone.get("crash_reason")
    hogs = [subprocess.Popen([sys.executable, "-c", HOG]) for _ in range(max(2, os.cpu_count() or 2))]
    try:
        loaded, loaded_json, loaded_series = _episode(tmp_path / "loaded")
    finally:
        for hog in hogs:
            hog.kill()
        for hog in hogs:
            hog.wait()
    assert loaded["termination"] == "time_limit", loaded.get("crash_reason")
    # A run that dropped a scan or needed the watchdog would not be reproducible; both are counted.
    for summary in (alone_json, loaded_json):
        assert summary["lockstep"] == {"scans_dropped": 0, "watchdog_timeouts": 0}
    assert alone_json["goals_selected"] >= 2 and alone_json["explored_pct"] > 20.0, alone_json
    assert _without_wall_time(alone_json) == _without_wall_time(loaded_json)
    assert alone_series == loaded_series
    rows = alone_series.strip().splitlines()
    assert len(rows) > 100, "one row per simulated second"
