"""Fault suite: the experiment runner itself SIGKILLed mid-sweep (real episodes of the small world).
Expected (exploration_experiments README, "Failure behaviour"): the next invocation with the same
command resumes, runs again only the episodes that had no summary.json (the ones that were running),
ends what the killed sweep left running (an episode it left that finished on its own is run again: no
runner recorded it), and no finished episode is lost or duplicated."""
import csv
import json
import os
import random
import signal
import subprocess
import sys
import time

from exploration_experiments.episodes.episode_runner import ATTEMPT_FILE
from exploration_experiments.episodes.process_cleanup import EPISODE_DIR_VARIABLE, is_alive, processes_with_environment
from exploration_experiments.episodes.world_resolution import repository_root

RUNS = "3"
EXPERIMENT = os.path.join(repository_root(), "src", "exploration_experiments", "scripts", "experiment")


def episode_dirs(out):
    root = os.path.join(out, "episodes")
    found = []
    for folder, _, files in os.walk(root):
        if "logs" in os.path.relpath(folder, root).split(os.sep):
            continue
        if os.path.isdir(os.path.join(folder, "logs")):
            found.append(folder)
    return sorted(found)


def has_summary(folder):
    """Finished as the runner counts it: a summary.json it recorded (no attempt marker left)."""
    if os.path.exists(os.path.join(folder, ATTEMPT_FILE)):
        return False
    try:
        return json.load(open(os.path.join(folder, "summary.json"))).get("termination") is not None
    except (OSError, ValueError):
        return False


def sweep(out, log):
    command = [sys.executable, EXPERIMENT, "--worlds", "small", "--strategies", "nbv", "--runs", RUNS, "--jobs", "2",
               "--time-limit", "40", "--out", out]
    env = dict(os.environ)
    env.pop("PARTIAL_MAP_EPISODE_COMMAND", None)
    return subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env)


def test_runner_killed_mid_sweep_resumes_only_the_running_episodes(tmp_path):
    out = str(tmp_path / "sweep")
    log_path = str(tmp_path / "sweep.log")
    # Kill once an episode has finished while another runs, after a seeded random extra delay (wall s).
    delay = random.Random("%s/runner" % os.environ.get("FAULT_SUITE_SEED", "7")).uniform(0.0, 1.0)
    with open(log_path, "ab") as log:
        first = sweep(out, log)
        deadline = time.monotonic() + 240.0
        finished, running = {}, []
        while time.monotonic() < deadline:
            assert first.poll() is None, "the sweep ended before it was killed: %s" % open(log_path).read()[-2000:]
            if any(has_summary(d) for d in episode_dirs(out)) and any(not has_summary(d) for d in episode_dirs(out)):
                time.sleep(delay)
                finished = {d: open(os.path.join(d, "summary.json")).read() for d in episode_dirs(out)
                            if has_summary(d)}
                running = [d for d in episode_dirs(out) if d not in finished]
                if running:
                    break
            time.sleep(0.1)
        assert finished and running, "no moment with an episode finished and one running within 240 s"
        orphans = {d: processes_with_environment(EPISODE_DIR_VARIABLE, d) for d in running}
        first.send_signal(signal.SIGKILL)
        first.wait()
        print("fault suite: runner killed with %d finished and %d running episodes" % (len(finished), len(running)))
        second = sweep(out, log)
        assert second.wait(timeout=300) == 0, "the resumed sweep failed: %s" % open(log_path).read()[-3000:]
    for folder, text in finished.items():
        assert open(os.path.join(folder, "summary.json")).read() == text, (
            "runner killed: the finished episode %s must be kept as it was" % folder)
    for folder, pids in orphans.items():
        left = [pid for pid in processes_with_environment(EPISODE_DIR_VARIABLE, folder) if is_alive(pid)]
        assert not left, "runner killed: the resumed sweep must end what the killed one left running in %s: %s" % (
            folder, left)
    invocations = [json.loads(line) for line in open(os.path.join(out, "invocations.jsonl"))]
    resumed = [record for record in invocations if record.get("actual_wall_s") is not None][-1]
    assert resumed["to_run"] == int(RUNS) - len(finished), (
        "runner killed: the next invocation must rerun only the unfinished episodes (%d finished, to_run %d)"
        % (len(finished), resumed["to_run"]))
    with open(os.path.join(out, "summary.csv")) as handle:
        rows = list(csv.DictReader(handle))
    keys = [row["episode_dir"] for row in rows]
    assert len(keys) == int(RUNS) and len(set(keys)) == int(RUNS), "every episode exactly once in summary.csv: %s" % keys
    for folder in running:
        summary = json.load(open(os.path.join(folder, "summary.json")))
        assert summary["termination"] in ("time_limit", "no_frontiers"), (
            "the episode that was running is run again to its end: %s (%s)" % (summary["termination"],
                                                                               summary.get("crash_reason")))
        with open(os.path.join(folder, "timeseries.csv")) as handle:
            times = [float(row["sim_time_s"]) for row in csv.DictReader(handle)]
        # Rows of a leftover of the killed attempt would go back in time (appended to the new file).
        assert times and times[0] < 1.0 and times == sorted(times), (
            "the rerun's timeseries.csv must be its own, not mixed with the killed attempt's")
