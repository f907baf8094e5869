"""Episode runner: isolation (own port, log dir, ROS home), completion, crash, hang/timeout, resume."""
import json
import os
import signal
import time

from exploration_experiments.episodes import episode_results as results
from exploration_experiments.episodes.episode_matrix import Episode, build_matrix
from exploration_experiments.episodes.episode_runner import RunnerConfig, episode_command, run_episode
from exploration_experiments.episodes.episode_scheduler import run_all, split_finished
from exploration_experiments.episodes.process_cleanup import is_alive, processes_with_marker


def _config(out_dir, **kwargs):
    return RunnerConfig(out_dir=str(out_dir), launch_file="/nowhere/explore.launch", time_limit_s=600,
                        poll_s=0.05, **kwargs)


def _episode(strategy="nbv", seed=0, world="w"):
    return Episode(world, "/tmp/%s.world" % world, strategy, 0.5, seed)


def test_default_command_is_roslaunch_with_the_contract_arguments(tmp_path, monkeypatch):
    monkeypatch.delenv("PARTIAL_MAP_EPISODE_COMMAND", raising=False)
    config = _config(tmp_path, start="1,2,0.5")
    command = episode_command(_episode(), "/r/e", config, 12345)
    assert command[:4] == ["roslaunch", "-p", "12345", "/nowhere/explore.launch"]
    assert set(command[4:]) == {"world:=/tmp/w.world", "strategy:=nbv", "alpha:=0.5", "seed:=0",
                                "results_dir:=/r/e", "time_limit:=600", "sync:=true", "start:=1,2,0.5",
                                "real_time_factor:=0"}


def test_finished_episode_is_isolated_and_summarised(tmp_path, fake_launch):
    summary = run_episode(_episode("layout", 3), _config(tmp_path))
    folder = os.path.join(str(tmp_path), "episodes", "w", "layout", "a0.5", "s3")
    seen = json.load(open(os.path.join(folder, "seen.json")))
    env = seen["env"]
    # An address of the episode's own in 127.0.0.0/8 (doc/loopback_only.md), the master on it.
    assert env["ROS_IP"] == env["ROS_HOSTNAME"] and env["ROS_IP"].startswith("127.")
    assert env["ROS_MASTER_URI"].startswith("http://%s:" % env["ROS_IP"])
    assert env["ROS_LOG_DIR"] == os.path.join(folder, "logs")
    assert env["ROS_HOME"] == os.path.join(folder, "ros_home")
    assert seen["pgid"] == seen["pid"], "the launch must lead its own process group"
    assert seen["args"]["results_dir"] == folder and seen["args"]["sync"] == "true"
    assert summary["termination"] == "no_frontiers" and summary["seed"] == 3
    assert summary["wall_time_s"] > 0
    on_disk = results.read_summary(folder)
    assert on_disk == summary
    assert len(results.read_timeseries(folder)) == 11


def test_crash_is_recorded_with_reason_partial_rows_and_logs(tmp_path, fake_launch):
    summary = run_episode(_episode("crash"), _config(tmp_path))
    assert summary["termination"] == "crashed"
    assert "status 1" in summary["crash_reason"] and "process has died" in summary["crash_reason"]
    assert summary["sim_time_s"] == 20.0 and summary["explored_pct"] == 20.0
    log = os.path.join(str(tmp_path), summary["log_dir"], "launch.log")
    assert "process has died" in open(log).read()


def test_launch_error_is_quoted_in_the_crash_reason(tmp_path, fake_launch):
    summary = run_episode(_episode("broken"), _config(tmp_path))
    assert summary["termination"] == "crashed" and summary["explored_pct"] == 0.0
    assert summary["crash_reason"].endswith("; RLException: while processing explore.launch: no such file")


def test_hang_is_killed_on_timeout_including_children_in_other_sessions(tmp_path, fake_launch):
    start = time.monotonic()
    summary = run_episode(_episode("hang"), _config(tmp_path, wall_timeout_s=2.0))
    assert time.monotonic() - start < 20
    assert summary["termination"] == "crashed"
    assert "timeout" in summary["crash_reason"]
    folder = _episode("hang").directory(str(tmp_path))
    child = int(open(os.path.join(folder, "child.pid")).read())
    deadline = time.monotonic() + 5
    while is_alive(child) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not is_alive(child), "a process of the episode survived the timeout"
    seen = json.load(open(os.path.join(folder, "seen.json")))
    assert not is_alive(seen["pid"])


def test_stall_watchdog_ends_an_episode_without_progress(tmp_path, fake_launch):
    summary = run_episode(_episode("hang"), _config(tmp_path, stall_timeout_s=1.0))
    assert summary["termination"] == "crashed" and "no progress" in summary["crash_reason"]


def test_a_dead_node_is_no_crash_while_rows_keep_coming(tmp_path, fake_launch):
    summary = run_episode(_episode("survive"), _config(tmp_path, died_grace_s=0.5))
    assert summary["termination"] == "no_frontiers", summary.get("crash_reason")


def test_lingering_launch_is_stopped_once_the_summary_exists(tmp_path, fake_launch):
    start = time.monotonic()
    summary = run_episode(_episode("linger"), _config(tmp_path))
    assert summary["termination"] == "no_frontiers"
    assert time.monotonic() - start < 20


def test_parallel_sweep_then_resume_skips_finished(tmp_path, fake_launch):
    worlds = [("w1", "/tmp/w1.world"), ("w2", "/tmp/w2.world")]
    episodes = build_matrix(worlds, ["nbv", "layout", "crash"], [0.5], 2, 0)
    config = _config(tmp_path)
    summaries = run_all(episodes, config, jobs=3, show_progress=False)
    assert len(summaries) == 12
    assert sum(s["termination"] == "crashed" for s in summaries.values()) == 4
    ports = {json.load(open(os.path.join(e.directory(str(tmp_path)), "seen.json")))["env"]["ROS_MASTER_URI"]
             for e in episodes}
    assert len(ports) == 12, "every episode needs its own master port"
    # Interrupted sweep: one summary lost -> only that episode runs again.
    victim = episodes[4]
    os.unlink(results.summary_path(victim.directory(str(tmp_path))))
    done, pending = split_finished(episodes, str(tmp_path))
    assert pending == [victim] and len(done) == 11
    again = run_all(pending, config, jobs=2, show_progress=False)
    assert list(again) == [victim.key]


def test_half_written_summary_counts_as_unfinished(tmp_path):
    episode = _episode()
    folder = episode.directory(str(tmp_path))
    os.makedirs(folder)
    with open(results.summary_path(folder), "w") as handle:
        handle.write('{"termination": "no_fr')
    assert split_finished([episode], str(tmp_path)) == ([], [episode])


def test_ctrl_c_stops_running_episodes_and_leaves_them_for_resume(tmp_path, fake_launch):
    import _thread
    import threading

    import pytest
    # "stopped" writes a crashed summary when stopped, as the navigator does: it must not count as a result.
    episodes = [_episode("hang", 0), _episode("stopped", 1), _episode("hang", 2)]
    # interrupt_main does nothing when SIGINT is ignored, as it is for a background job of a
    # non-interactive shell: install Python's handler for this test.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(3.0, _thread.interrupt_main)
    timer.start()
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        run_all(episodes, _config(tmp_path), jobs=2, show_progress=False)
    timer.cancel()
    signal.signal(signal.SIGINT, previous)
    assert time.monotonic() - start < 30
    done, pending = split_finished(episodes, str(tmp_path))
    assert done == [] and pending == episodes
    for episode in episodes[:2]:
        seen = os.path.join(episode.directory(str(tmp_path)), "seen.json")
        if os.path.exists(seen):
            assert not is_alive(json.load(open(seen))["pid"])


def test_no_marked_process_outlives_the_tests():
    # Guard against leaks from the tests above: any process with an episode marker whose working
    # directory is a pytest temporary folder was started by them. Killed processes may take a moment
    # to disappear on a loaded machine, so survivors get a few seconds.
    def leaked():
        found = []
        for name in os.listdir("/proc"):
            if not name.isdigit():
                continue
            try:
                env = open("/proc/%s/environ" % name, "rb").read().split(b"\0")
                cwd = os.readlink("/proc/%s/cwd" % name)
            except OSError:
                continue
            if any(e.startswith(b"PARTIAL_MAP_EPISODE_TOKEN=") for e in env) and "pytest-of-" in cwd:
                found.append(int(name))
        return [pid for pid in found if is_alive(pid)]
    deadline = time.monotonic() + 10
    while leaked() and time.monotonic() < deadline:
        time.sleep(0.2)
    survivors = leaked()
    assert survivors == [], survivors
    assert processes_with_marker("not-a-token") == []


def test_a_respawned_node_is_no_death_of_the_episode():
    from exploration_experiments.episodes.episode_runner import unrecovered_deaths
    output = ("\x1b[31m[exploration-5] process has died [pid 3675, exit code -9, cmd exploration].\x1b[0m\n"
              "[exploration-5] restarting process\n"
              "process[exploration-5]: started with pid [3807]\n")
    assert unrecovered_deaths(output) == []
    output += ("\x1b[31m=====REQUIRED process [grid_slam-3] has died!\n"
               "process has died [pid 5823, exit code -9, cmd grid_slam]\n")
    assert unrecovered_deaths(output) == ["REQUIRED process [grid_slam-3] has died!",
                                          "process has died [pid 5823, exit code -9, cmd grid_slam]"]


def test_a_summary_no_runner_recorded_counts_as_unfinished(tmp_path, fake_launch):
    # An episode left running by a runner killed with SIGKILL may finish on its own: its summary.json
    # is there but the attempt marker too, so the next sweep runs it again.
    from exploration_experiments.episodes.episode_runner import ATTEMPT_FILE
    episode = _episode("nbv", 4)
    run_episode(episode, _config(tmp_path))
    folder = episode.directory(str(tmp_path))
    assert not os.path.exists(os.path.join(folder, ATTEMPT_FILE))
    assert split_finished([episode], str(tmp_path)) == ([episode], [])
    with open(os.path.join(folder, ATTEMPT_FILE), "w") as handle:
        handle.write("{}")
    assert split_finished([episode], str(tmp_path)) == ([], [episode])
