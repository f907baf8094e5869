"""Loopback only, one address per episode (doc/loopback_only.md): during a two-job run of the real
`experiment` command (the small world, nbv, 2 seeds, 120 simulated s at 4x real time) every listening TCP
socket of every process of the episodes (master, roslaunch, rosout, each node; read from /proc) is on a
loopback address, all of an episode's on one address, and the two episodes' addresses differ."""
import collections
import json
import os
import subprocess
import sys
import time

from exploration_experiments.episodes.listening_sockets import is_loopback, listening_addresses
from exploration_experiments.episodes.process_cleanup import episode_processes_under

WS = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
# roscpp processes of explore.launch (nbv: no map_analyzer) and the master, each seen listening.
EXPECTED = {"simulator", "grid_slam", "move_base", "exploration", "navigator", "rosout", "rosmaster"}


def label(pid):
    try:
        with open("/proc/%d/cmdline" % pid, "rb") as handle:
            args = [a.decode(errors="replace") for a in handle.read().split(b"\0") if a]
    except OSError:
        return None
    for a in args:
        if a.startswith("__name:="):
            return a[len("__name:="):]
    names = " ".join(os.path.basename(a) for a in args[:3])
    return next((p for p in ("rosmaster", "roslaunch") if p in names), os.path.basename(args[0]) if args else None)


def summaries(out):
    """{episode folder: summary.json} of the episodes the runner has recorded (no attempt.json left)."""
    found = {}
    for folder, _, names in os.walk(str(out)):
        if "summary.json" in names and "attempt.json" not in names:
            try:
                with open(os.path.join(folder, "summary.json")) as handle:
                    found[folder] = json.load(handle)
            except (OSError, ValueError):
                continue
    return found


def test_two_job_run_listens_on_one_loopback_address_per_episode(tmp_path):
    out = tmp_path / "exp"
    command = [sys.executable, os.path.join(WS, "src", "exploration_experiments", "scripts", "experiment"),
               "--worlds", "small", "--strategies", "nbv", "--runs", "2", "--jobs", "2", "--time-limit", "120",
               # At most 4x real time, so every node lives at least 30 wall s: uncapped, a lockstep episode of
               # the small world can be over in seconds, and one pass over /proc on a loaded machine missed
               # the navigator.
               "--launch-arg", "real_time_factor:=4", "--out", str(out)]
    env = dict(os.environ)
    env.pop("PARTIAL_MAP_EPISODE_COMMAND", None)
    log = open(str(tmp_path / "experiment.log"), "wb")
    run = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    seen = collections.defaultdict(set)        # episode folder -> {(address, port, label)}
    deadline = time.monotonic() + 300.0
    passes = 0
    try:
        # 120 simulated s (not less): the nodes launched last (exploration, navigator) live only while the
        # episode runs, and on a loaded machine a pass over /proc has taken seconds.
        while run.poll() is None and time.monotonic() < deadline:
            passes += 1
            processes = episode_processes_under(str(out))
            for pid, folder in processes.items():
                name = label(pid)
                for address, port in listening_addresses(pid):
                    seen[folder].add((address, port, name))
            # Both episodes recorded and gone: the report that follows (oracle bound, figures) listens on
            # nothing and has taken minutes on a loaded machine, so the run is ended there.
            if not processes and len(summaries(out)) == 2:
                break
            time.sleep(0.2)
    finally:
        if run.poll() is None:
            run.terminate()
            try:
                run.wait(timeout=15)
            except subprocess.TimeoutExpired:   # busy in the report, which has nothing left to stop
                run.kill()
        run.wait(timeout=60)
        log.close()
    output = open(str(tmp_path / "experiment.log"), errors="replace").read()[-3000:]
    done = summaries(out)
    assert len(done) == 2 and all(s["termination"] != "crashed" for s in done.values()), (
        "both episodes must finish (not crashed): %s\n%s" % (done, output))
    print("loopback only: %d passes over /proc" % passes)
    assert len(seen) == 2, "both episodes must have been seen listening (%s):\n%s" % (sorted(seen), output)
    addresses = {}
    for folder, sockets in seen.items():
        outside = sorted(s for s in sockets if not is_loopback(s[0]))
        assert not outside, "%s listens off loopback: %s" % (folder, outside)
        own = {s[0] for s in sockets}
        assert len(own) == 1, "%s listens on more than one address: %s" % (folder, sorted(sockets))
        labels = {s[2] for s in sockets}
        assert EXPECTED <= labels, "%s: not every process was seen listening (missing %s)" % (
            folder, sorted(EXPECTED - labels))
        addresses[folder] = own.pop()
        print("loopback only: %s on %s: %s" % (os.path.relpath(folder, str(out)), addresses[folder],
                                               sorted((s[2], s[1]) for s in sockets)))
    assert len(set(addresses.values())) == 2, "the two episodes share an address: %s" % addresses
