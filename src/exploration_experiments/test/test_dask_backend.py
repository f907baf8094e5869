"""The Dask backend (experiment --cluster local:N / --scheduler tcp://HOST:PORT) with the fake launch: a sweep
on a 2-worker LocalCluster writes the folder the local pool writes, a worker killed mid-episode loses
nothing, and the episode files come back as data. Everything binds to 127.0.0.1."""
import csv
import json
import os
import signal
import threading
import time

import pytest

from exploration_experiments.episodes import dask_backend
from exploration_experiments.episodes.experiment_cli import main
from exploration_experiments.episodes.process_cleanup import is_alive
from test_worlds import write_tiny_world

distributed = pytest.importorskip("distributed")

WALL_TIME_FIELDS = ("wall_time_s",)


def _sweep_argv(world, out, *backend):
    return ["--worlds", world, "--strategies", "nbv,layout", "--runs", "2", "--time-limit", "300",
            "--out", out] + list(backend)


def _tree(out):
    """Every file and folder under DIR/episodes, relative."""
    found = set()
    for folder, dirs, files in os.walk(os.path.join(out, "episodes")):
        for name in dirs + files:
            found.add(os.path.relpath(os.path.join(folder, name), out))
    return found


def _without_wall_time(summary):
    return {key: value for key, value in summary.items() if key not in WALL_TIME_FIELDS}


def _summary_rows(out):
    with open(os.path.join(out, "summary.csv")) as handle:
        return [_without_wall_time(row) for row in csv.DictReader(handle)]


def assert_same_results(pool_out, dask_out):
    """Same files, same summaries apart from wall time, same timeseries, same summary.csv rows."""
    tree = _tree(pool_out)
    assert tree == _tree(dask_out)
    summaries = [path for path in tree if path.endswith("summary.json")]
    assert len(summaries) == 4
    for path in summaries:
        expected = json.load(open(os.path.join(pool_out, path)))
        got = json.load(open(os.path.join(dask_out, path)))
        assert _without_wall_time(got) == _without_wall_time(expected), path
        assert got["wall_time_s"] > 0
        timeseries = path.replace("summary.json", "timeseries.csv")
        assert open(os.path.join(dask_out, timeseries), "rb").read() == \
            open(os.path.join(pool_out, timeseries), "rb").read()
    assert _summary_rows(dask_out) == _summary_rows(pool_out)
    for name in ("summary.csv", "comparison.csv", "report.md", "invocations.jsonl"):
        assert os.path.isfile(os.path.join(dask_out, name)), name
    assert sorted(os.listdir(os.path.join(dask_out, "figures"))) == sorted(os.listdir(os.path.join(pool_out, "figures")))


def _listening_addresses(pids):
    """(hex address, hex port) of every listening TCP socket of these processes, from /proc."""
    inodes = set()
    for pid in pids:
        for fd in os.listdir("/proc/%d/fd" % pid):
            try:
                link = os.readlink("/proc/%d/fd/%s" % (pid, fd))
            except OSError:
                continue
            if link.startswith("socket:["):
                inodes.add(link[len("socket:["):-1])
    found = []
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        with open(table) as handle:
            for line in handle.readlines()[1:]:
                fields = line.split()
                if fields[3] == "0A" and fields[9] in inodes:   # 0A = LISTEN
                    found.append(tuple(fields[1].split(":")))
    return found


def _is_loopback(hex_address):
    # /proc/net/tcp writes IPv4 in host (little-endian) order: 127.x.y.z ends in 7F; tcp6 ::1 is one pattern.
    return hex_address.endswith("7F") if len(hex_address) == 8 else hex_address == "0" * 24 + "01000000"


def _invocations(out):
    return [json.loads(line) for line in open(os.path.join(out, "invocations.jsonl"))]


def test_cluster_and_scheduler_options_are_checked():
    assert dask_backend.parse_cluster("local:3") == 3
    assert dask_backend.parse_scheduler("tcp://10.0.0.5:8786/") == "tcp://10.0.0.5:8786"
    for bad in ("local:0", "local:", "3", "remote:2"):
        with pytest.raises(ValueError):
            dask_backend.parse_cluster(bad)
    for bad in ("10.0.0.5:8786", "tcp://host", "http://host:8787"):
        with pytest.raises(ValueError):
            dask_backend.parse_scheduler(bad)
    with pytest.raises(SystemExit):
        main(["--worlds", "a", "--out", "D", "--cluster", "local:2", "--scheduler", "tcp://127.0.0.1:1"])


def test_episode_files_travel_as_data(tmp_path):
    source = tmp_path / "worker" / "episode"
    (source / "logs" / "run-1").mkdir(parents=True)
    (source / "ros_home").mkdir()
    (source / "logs" / "run-1" / "node.log").write_bytes(b"x" * 10)
    (source / "logs" / "latest").symlink_to(source / "logs" / "run-1")
    (source / "timeseries.csv").write_text("sim_time_s\n1\n")
    (source / "summary.json").write_text('{"termination": "no_frontiers"}\n')
    payload = dask_backend.collect_files(str(source))
    assert payload["dirs"] == ["logs", "logs/run-1", "ros_home"]
    assert payload["links"] == {"logs/latest": "run-1"}
    target = tmp_path / "client" / "episode"
    target.mkdir(parents=True)
    (target / "stale.txt").write_text("left by an interrupted attempt")
    dask_backend.write_episode_folder(str(target), dict(payload, summary={}))
    assert sorted(p.relative_to(target).as_posix() for p in target.rglob("*")) == [
        "logs", "logs/latest", "logs/run-1", "logs/run-1/node.log", "ros_home", "summary.json", "timeseries.csv"]
    assert (target / "logs" / "latest" / "node.log").read_bytes() == b"x" * 10
    assert (target / "summary.json").read_bytes() == (source / "summary.json").read_bytes()
    with pytest.raises(ValueError):
        dask_backend.write_episode_folder(str(target), {"files": {"../escape": b""}, "dirs": [], "summary": {}})


def test_local_cluster_sweep_writes_what_the_local_pool_writes(tmp_path, fake_launch, monkeypatch, capsys):
    world = write_tiny_world(str(tmp_path))
    listening = []
    run_all = dask_backend.DaskBackend.run_all

    def run_all_and_look_at_the_sockets(backend, *args, **kwargs):
        pids = [os.getpid()] + [worker.pid for worker in backend.cluster.workers.values()]
        listening.extend(_listening_addresses(pids))
        return run_all(backend, *args, **kwargs)

    monkeypatch.setattr(dask_backend.DaskBackend, "run_all", run_all_and_look_at_the_sockets)
    pool_out, dask_out = str(tmp_path / "pool"), str(tmp_path / "dask")
    assert main(_sweep_argv(world, pool_out, "--jobs", "2")) == 0
    capsys.readouterr()
    assert main(_sweep_argv(world, dask_out, "--cluster", "local:2")) == 0
    printed = capsys.readouterr().out
    assert "0 finished before, 4 to run on Dask local:2 (2 worker threads now)" in printed
    assert_same_results(pool_out, dask_out)
    # scheduler, 2 workers and 2 nannies, each with its protocol and HTTP (no dashboard) port: loopback only
    assert len(listening) >= 5 and all(_is_loopback(address) for address, _ in listening), listening
    started, ended = _invocations(dask_out)
    assert started["backend"]["kind"] == ended["backend"]["kind"] == "dask"
    assert ended["backend"]["cluster"] == "local:2" and ended["backend"]["workers"] == 2
    assert ended["backend"]["scheduler"].startswith("tcp://127.0.0.1:")
    assert ended["backend"]["hosts"] and ended["actual_wall_s"] > 0
    assert _invocations(pool_out)[-1]["backend"] == {"kind": "local pool", "jobs": 2}
    # Resume: nothing left to run, so no cluster is started and nothing is rewritten.
    summary = os.path.join(dask_out, "episodes", "tiny", "nbv", "a0.5", "s0", "summary.json")
    mtime = os.path.getmtime(summary)
    assert main(_sweep_argv(world, dask_out, "--cluster", "local:2")) == 0
    assert "4 finished before, 0 to run" in capsys.readouterr().out
    assert os.path.getmtime(summary) == mtime


def test_a_worker_killed_mid_episode_loses_nothing(tmp_path, fake_launch, monkeypatch, capsys):
    world = write_tiny_world(str(tmp_path))
    scratch = tmp_path / "worker-tmp"
    scratch.mkdir()
    # The workers inherit these: episodes that last, and a scratch folder this test can watch.
    monkeypatch.setenv("FAKE_EPISODE_SECONDS", "2")
    monkeypatch.setenv("TMPDIR", str(scratch))
    killed = {}
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                       dashboard_address=None)
    try:
        def kill_a_worker_mid_episode():
            deadline = time.monotonic() + 60
            while time.monotonic() < deadline and not killed:
                for seen in scratch.glob("partial_map-dask-*/*/episodes/*/*/*/*/seen.json"):
                    attempt = seen.relative_to(scratch).parts[1]      # <worker pid>-<attempt id>
                    worker_pid = int(attempt.split("-")[0])
                    pids = [worker.pid for worker in cluster.workers.values()]
                    assert worker_pid in pids, (worker_pid, pids)
                    try:
                        killed["episode_pid"] = json.load(open(seen))["pid"]
                    except (OSError, ValueError):   # still being written
                        continue
                    killed["key"] = "/".join(seen.parent.parts[-4:])
                    os.kill(worker_pid, signal.SIGKILL)
                    killed["worker_pid"] = worker_pid
                    break
                time.sleep(0.05)

        killer = threading.Thread(target=kill_a_worker_mid_episode, daemon=True)
        killer.start()
        out = str(tmp_path / "dask")
        assert main(_sweep_argv(world, out, "--scheduler", cluster.scheduler_address)) == 0
        killer.join(5)
        assert "worker_pid" in killed, "no episode was seen running"
        assert killed["worker_pid"] not in [worker.pid for worker in cluster.workers.values()]
        summaries = [json.load(open(os.path.join(out, "episodes", "tiny", s, "a0.5", "s%d" % seed, "summary.json")))
                     for s in ("nbv", "layout") for seed in (0, 1)]
        assert [s["termination"] for s in summaries] == ["no_frontiers"] * 4
        # The killed worker's episode was run again from the start: its whole 2 s, on a live worker.
        rerun = json.load(open(os.path.join(out, "episodes", killed["key"], "summary.json")))
        assert rerun["wall_time_s"] >= 2.0
        ended = _invocations(out)[-1]
        assert ended["backend"]["scheduler"] == cluster.scheduler_address and ended["backend"]["workers"] == 2
        # What the dead worker left running on this machine was ended by the next task that started here.
        deadline = time.monotonic() + 15
        while is_alive(killed["episode_pid"]) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not is_alive(killed["episode_pid"])
    finally:
        cluster.close()
    monkeypatch.delenv("FAKE_EPISODE_SECONDS")
    pool_out = str(tmp_path / "pool")
    assert main(_sweep_argv(world, pool_out, "--jobs", "2")) == 0
    assert_same_results(pool_out, out)
    assert not list(scratch.glob("partial_map-dask-*/*/episodes")), "scratch folders are removed"


def test_ctrl_c_stops_the_episodes_on_the_workers(tmp_path, fake_launch):
    """Ctrl-C in a terminal signals the whole process group, the local cluster's worker too: the worker
    outlives it, the client cancels the tasks, the worker ends its episode, the report is written, exit 130."""
    import subprocess
    import sys
    world = write_tiny_world(str(tmp_path))
    scratch = tmp_path / "worker-tmp"
    scratch.mkdir()
    out = str(tmp_path / "out")
    script = os.path.join(os.path.dirname(__file__), "..", "scripts", "experiment")
    # One worker is enough (nbv runs first, then hang) and starts faster on a loaded machine.
    sweep = subprocess.Popen([sys.executable, script, "--worlds", world, "--strategies", "nbv,hang", "--runs", "1",
                              "--cluster", "local:1", "--out", out], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, env=dict(os.environ, TMPDIR=str(scratch)), start_new_session=True)
    finished = os.path.join(out, "episodes", "tiny", "nbv", "a0.5", "s0", "summary.json")
    deadline = time.monotonic() + 60
    hang = []
    while time.monotonic() < deadline and not (hang and os.path.exists(finished)):
        hang = list(scratch.glob("partial_map-dask-*/*/episodes/tiny/hang/a0.5/s0/seen.json"))
        time.sleep(0.2)
    assert hang and os.path.exists(finished), "the episodes did not start"
    seen = json.load(open(hang[0]))
    launch_pid = seen["pid"]
    # The workers survive Ctrl-C by a handler of their own; the launch must still get SIGINT's default,
    # roslaunch's clean shutdown.
    assert seen["sigint_ignored"] is False
    os.killpg(sweep.pid, signal.SIGINT)
    try:
        # Generous: closing a LocalCluster takes tens of seconds when the machine is loaded.
        _, err = sweep.communicate(timeout=240)
    except subprocess.TimeoutExpired:
        os.killpg(sweep.pid, signal.SIGKILL)
        _, err = sweep.communicate()
        raise AssertionError("the sweep did not end within 240 s of Ctrl-C:\n" + err[-3000:])
    assert sweep.returncode == 130, err
    assert "interrupted" in err
    assert os.path.isfile(os.path.join(out, "report.md")) and os.path.isfile(finished)
    assert not os.path.exists(os.path.join(out, "episodes", "tiny", "hang", "a0.5", "s0"))
    assert not is_alive(launch_pid)
    assert not list(scratch.glob("partial_map-dask-*/*")), "scratch folders are removed"
