"""The runner with the real roslaunch (its default command): a master of its own on a loopback port,
logs in the episode folder, and no node left behind after a timeout (nodes live in sessions of their own)."""
import json
import os
import socket
import time

from exploration_experiments.episodes.episode_matrix import Episode
from exploration_experiments.episodes.episode_runner import RunnerConfig, run_episode
from exploration_experiments.episodes.episode_scheduler import run_all
from exploration_experiments.episodes.process_cleanup import is_alive

HERE = os.path.dirname(os.path.abspath(__file__))


def _config(out_dir, **kwargs):
    return RunnerConfig(out_dir=str(out_dir), launch_file=os.path.join(HERE, "fake_explore.launch"),
                        time_limit_s=60, poll_s=0.1, **kwargs)


def _port_free(uri):
    host, port = uri.split("//", 1)[1].strip("/").rsplit(":", 1)
    with socket.socket() as probe:
        return probe.connect_ex((host, int(port))) != 0


def test_two_parallel_episodes_have_their_own_masters(tmp_path, monkeypatch):
    monkeypatch.delenv("PARTIAL_MAP_EPISODE_COMMAND", raising=False)
    episodes = [Episode("w", "/tmp/w.world", "nbv", 0.5, seed) for seed in (0, 1)]
    summaries = run_all(episodes, _config(tmp_path), jobs=2, show_progress=False)
    seen = []
    for episode in episodes:
        folder = episode.directory(str(tmp_path))
        assert summaries[episode.key]["termination"] == "no_frontiers"
        info = json.load(open(os.path.join(folder, "seen.json")))
        # Each episode on a loopback address of its own, its node advertised on it (doc/loopback_only.md).
        address = info["master"].split("//", 1)[1].rsplit(":", 1)[0]
        assert address.startswith("127.") and info["node_uri"].startswith("http://%s:" % address)
        publishers = {name for name, _ in info["nodes"]}
        assert "/rosout" in publishers
        logs = [name for _, _, names in os.walk(os.path.join(folder, "logs")) for name in names]
        assert any(name.startswith("roslaunch-") for name in logs), logs     # ROS_LOG_DIR was honoured
        assert any(name.startswith("master") for name in logs), logs
        seen.append(address)
        assert _port_free(info["master"]), "the episode's master outlived it"
    assert seen[0] != seen[1]


def test_timeout_ends_roslaunch_master_and_nodes(tmp_path, monkeypatch):
    monkeypatch.delenv("PARTIAL_MAP_EPISODE_COMMAND", raising=False)
    episode = Episode("w", "/tmp/w.world", "hang", 0.5, 0)
    start = time.monotonic()
    # The timeout must come after the node is up (it writes seen.json first): on a loaded machine roslaunch,
    # the master and a rospy node have taken more than 8 s to start.
    summary = run_episode(episode, _config(tmp_path, wall_timeout_s=20.0))
    assert summary["termination"] == "crashed" and "timeout" in summary["crash_reason"]
    assert time.monotonic() - start < 57
    info = json.load(open(os.path.join(episode.directory(str(tmp_path)), "seen.json")))
    assert not is_alive(info["pid"]), "the node (in its own session) survived"
    assert _port_free(info["master"])
    log = open(os.path.join(episode.directory(str(tmp_path)), "logs", "launch.log")).read()
    assert "roslaunch" in log
