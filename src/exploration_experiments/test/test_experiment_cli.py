"""The experiment command end to end with the fake launch: matrix, estimate, episodes, oracle, report, resume."""
import csv
import json
import os
import subprocess
import sys

import pytest

from exploration_experiments.episodes.experiment_cli import main, parser
from test_worlds import write_tiny_world


def test_cli_contract_and_bad_input(tmp_path, capsys):
    args = parser().parse_args(["--worlds", "a,b", "--strategies", "nbv", "--alpha", "0.25,0.5", "--runs", "3",
                                "--seed", "7", "--jobs", "2", "--time-limit", "900", "--start", "1,2,0.5",
                                "--out", "D"])
    assert (args.alpha, args.runs, args.seed, args.jobs, args.time_limit, args.start) == (
        [0.25, 0.5], 3, 7, 2, 900.0, [1.0, 2.0, 0.5])
    for bad in (["--alpha", "2"], ["--start", "1,2"], ["--runs", "0"], ["--jobs", "x"]):
        with pytest.raises(SystemExit):
            parser().parse_args(["--worlds", "a", "--out", "D"] + bad)
    assert main(["--worlds", str(tmp_path / "missing.world"), "--out", str(tmp_path / "o")]) == 2
    assert "does not exist" in capsys.readouterr().err


def test_sweep_writes_results_report_and_resumes(tmp_path, fake_launch, capsys):
    world = write_tiny_world(str(tmp_path))
    out = str(tmp_path / "out")
    argv = ["--worlds", world, "--strategies", "nbv,layout,layout_es", "--runs", "2", "--jobs", "2",
            "--time-limit", "300", "--out", out]
    assert main(argv) == 0
    printed = capsys.readouterr().out
    assert "6 episodes" in printed and "0 finished before, 6 to run" in printed
    assert "estimated wall time: " in printed and "actual wall time: " in printed
    for strategy in ("nbv", "layout", "layout_es"):
        for seed in (0, 1):
            folder = os.path.join(out, "episodes", "tiny", strategy, "a0.5", "s%d" % seed)
            summary = json.load(open(os.path.join(folder, "summary.json")))
            assert summary["world"] == "tiny" and summary["seed"] == seed
            assert os.path.isfile(os.path.join(folder, "timeseries.csv"))
    with open(os.path.join(out, "summary.csv")) as handle:
        assert len(list(csv.DictReader(handle))) == 6
    report = open(os.path.join(out, "report.md")).read()
    assert "## Table 6.12 form" in report and "## Oracle bound" in report
    assert "figures/tiny_a0.5_explored_vs_time.png" in report
    assert "Sweeps that ran the episodes in this folder" in report and ": 6 episodes in 0:00:" in report
    assert os.path.isfile(os.path.join(out, "figures", "tiny_a0.5_explored_vs_time.png"))
    # Resume: nothing left to run, same results.
    mtime = os.path.getmtime(os.path.join(out, "episodes", "tiny", "nbv", "a0.5", "s0", "summary.json"))
    assert main(argv) == 0
    printed = capsys.readouterr().out
    assert "6 finished before, 0 to run" in printed and "finished episodes of the same cell" not in printed
    assert os.path.getmtime(os.path.join(out, "episodes", "tiny", "nbv", "a0.5", "s0", "summary.json")) == mtime
    # Growing the matrix runs only the new cells, and the estimate now uses the finished ones.
    assert main(argv[:3] + ["nbv,layout,layout_es,nearest"] + argv[4:]) == 0
    printed = capsys.readouterr().out
    assert "8 episodes" in printed and "6 finished before, 2 to run" in printed
    assert "finished episodes of the same world" in printed


def test_script_runs_under_rosrun_layout(tmp_path, fake_launch):
    script = os.path.join(os.path.dirname(__file__), "..", "scripts", "experiment")
    done = subprocess.run([sys.executable, script, "--help"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0 and "--time-limit" in done.stdout


def test_a_second_sweep_in_the_same_folder_is_refused(tmp_path, capsys):
    from exploration_experiments.episodes.results_lock import ResultsLock
    world = write_tiny_world(str(tmp_path))
    out = tmp_path / "out"
    out.mkdir()
    with ResultsLock(str(out)):
        assert main(["--worlds", world, "--runs", "1", "--out", str(out)]) == 2
    assert "another experiment (pid %d)" % os.getpid() in capsys.readouterr().err


def test_launch_args_reach_every_episode_command_and_bad_ones_are_refused():
    from exploration_experiments.episodes.episode_matrix import Episode
    from exploration_experiments.episodes.episode_runner import RunnerConfig, launch_arguments
    args = parser().parse_args(["--worlds", "a", "--out", "D", "--launch-arg", "goal_clearance:=0",
                                "--launch-arg", "es_open_frontier_length:=1.0"])
    assert args.launch_arg == ["goal_clearance:=0", "es_open_frontier_length:=1.0"]
    for bad in ("goal_clearance=0", ":=1", "x:=", "seed:=3", "a b:=1"):
        with pytest.raises(SystemExit):
            parser().parse_args(["--worlds", "a", "--out", "D", "--launch-arg", bad])
    config = RunnerConfig(out_dir="D", launch_file="L", time_limit_s=60, launch_args=tuple(args.launch_arg))
    command = launch_arguments(Episode("w", "/w.world", "nbv", 0.5, 1), "E", config)
    assert command[-2:] == ["goal_clearance:=0", "es_open_frontier_length:=1.0"]
    assert "seed:=1" in command
    # Lockstep runs as fast as the stack allows unless a factor is given.
    assert "real_time_factor:=0" in command
    capped = RunnerConfig(out_dir="D", launch_file="L", time_limit_s=60, launch_args=("real_time_factor:=5",))
    assert [a for a in launch_arguments(Episode("w", "/w.world", "nbv", 0.5, 1), "E", capped)
            if a.startswith("real_time_factor")] == ["real_time_factor:=5"]
    free = RunnerConfig(out_dir="D", launch_file="L", time_limit_s=60, sync=False)
    assert not any(a.startswith("real_time_factor") for a in launch_arguments(Episode("w", "/w.world", "nbv", 0.5, 1),
                                                                               "E", free))


def test_oracles_only_for_worlds_with_episodes(tmp_path, fake_launch):
    """An interrupted sweep reports only the worlds it reached: no oracle (minutes on a large world)
    is computed for a world without episodes."""
    from exploration_experiments.reports.report_outputs import build_outputs
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    first = write_tiny_world(str(tmp_path / "a"))
    second = write_tiny_world(str(tmp_path / "b"))
    with open(second, "a") as handle:
        handle.write("# another world: another oracle cache key\n")
    out = str(tmp_path / "out")
    assert main(["--worlds", first, "--strategies", "nbv", "--runs", "1", "--out", out]) == 0
    assert len(os.listdir(os.path.join(out, "oracle"))) == 1
    worlds = [("tiny", first), ("other", second)]
    build_outputs(out, worlds, None, ["experiment ..."])
    assert len(os.listdir(os.path.join(out, "oracle"))) == 1
    assert "## Oracle bound" in open(os.path.join(out, "report.md")).read()


def test_sigterm_stops_the_sweep_like_ctrl_c(tmp_path, fake_launch):
    """A sweep run in the background (SIGINT ignored, as a shell does for its background jobs) ends on
    SIGTERM: running episodes stopped and left for resume, report written, exit status 130."""
    import signal
    import time
    world = write_tiny_world(str(tmp_path))
    out = str(tmp_path / "out")
    script = os.path.join(os.path.dirname(__file__), "..", "scripts", "experiment")
    sweep = subprocess.Popen([sys.executable, script, "--worlds", world, "--strategies", "nbv,hang",
                              "--runs", "1", "--jobs", "2", "--out", out],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    hang = os.path.join(out, "episodes", "tiny", "hang", "a0.5", "s0", "seen.json")
    finished = os.path.join(out, "episodes", "tiny", "nbv", "a0.5", "s0", "summary.json")
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and not (os.path.exists(hang) and os.path.exists(finished)):
        time.sleep(0.2)
    assert os.path.exists(hang) and os.path.exists(finished), "the episodes did not start"
    sweep.send_signal(signal.SIGINT)  # ignored, as for a background job
    time.sleep(1.0)
    assert sweep.poll() is None
    sweep.send_signal(signal.SIGTERM)
    _, err = sweep.communicate(timeout=60)
    assert sweep.returncode == 130, err
    assert "interrupted" in err
    assert os.path.isfile(os.path.join(out, "report.md"))
    assert not os.path.exists(os.path.join(out, "episodes", "tiny", "hang", "a0.5", "s0", "summary.json"))
    assert os.path.isfile(finished)
    from exploration_experiments.episodes.process_cleanup import is_alive
    assert not is_alive(json.load(open(hang))["pid"])


def test_bad_arguments_are_refused_before_any_episode_runs(tmp_path, monkeypatch, capsys):
    from exploration_experiments.episodes.episode_runner import COMMAND_OVERRIDE_VARIABLE
    monkeypatch.delenv(COMMAND_OVERRIDE_VARIABLE, raising=False)
    world = write_tiny_world(str(tmp_path))
    out = str(tmp_path / "out")
    assert main(["--worlds", world, "--strategies", "nbv,layuot", "--out", out]) == 2
    assert "unknown strategy 'layuot'; known: nearest, nbv" in capsys.readouterr().err
    assert main(["--worlds", "%s,%s" % (world, world), "--strategies", "nbv", "--out", out]) == 2
    assert "is given twice" in capsys.readouterr().err
    assert main(["--worlds", world, "--strategies", "nbv", "--out", "/proc/no/such/folder"]) == 2
    assert "cannot write the results folder" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["--worlds", world, "--strategies", "nbv", "--time-limit", "-5", "--out", out])
    assert "must be positive" in capsys.readouterr().err
    assert not os.path.exists(os.path.join(out, "episodes"))


def test_known_strategies_are_the_exploration_nodes():
    import re
    from exploration_experiments.episodes.experiment_cli import KNOWN_STRATEGIES
    factory = os.path.join(os.path.dirname(__file__), "..", "..", "partial_map", "src", "strategies",
                           "strategy_factory.cpp")
    names = re.search(r"names\{([^}]*)\}", open(factory).read()).group(1)
    assert set(re.findall(r'"([a-z_]+)"', names)) == set(KNOWN_STRATEGIES)
