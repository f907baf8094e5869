"""One real episode of the whole stack (launch/explore.launch on the bundled `small` world, lockstep,
real_time_factor 0; or free-running with sync=False) run by the experiment runner, with one node SIGKILLed by kill_node.py at a
seeded random simulated time. What the fault suite's tests drive; the expected outcomes are theirs.

FAULT_SUITE_SEED (default 7) seeds the kill times; each test prints the time it drew."""
import csv
import json
import os
import random
import re
import subprocess
import sys
import threading
import time

from exploration_experiments.episodes import episode_results as results
from exploration_experiments.episodes.episode_matrix import Episode
from exploration_experiments.episodes.episode_runner import LAUNCH_LOG, MASTER_LINE_PREFIX, RunnerConfig, run_episode
from exploration_experiments.episodes.world_resolution import repository_root, resolve_world

HERE = os.path.dirname(os.path.abspath(__file__))
KILL_NODE = os.path.join(HERE, "kill_node.py")
MASTER_LINE = re.compile("^" + re.escape(MASTER_LINE_PREFIX) + r"(\S+)$", re.MULTILINE)


def kill_time(case, low, high):
    """A simulated time in [low, high], drawn from FAULT_SUITE_SEED and the case's name."""
    seed = int(os.environ.get("FAULT_SUITE_SEED", "7"))
    value = random.Random("%d/%s" % (seed, case)).uniform(low, high)
    print("fault suite: %s: kill at %.1f simulated s (FAULT_SUITE_SEED=%d)" % (case, value, seed))
    return value


class FaultEpisode:
    """Run the episode in a thread; kill() acts inside its graph; finish() waits for the runner."""

    def __init__(self, out_dir, strategy="nbv", time_limit=120.0, seed=0, launch_args=(), died_grace_s=20.0,
                 sync=True):
        world, path = resolve_world("small", repository_root())
        self.episode = Episode(world, path, strategy, 0.5, seed)
        self.config = RunnerConfig(out_dir=str(out_dir), launch_file=os.path.join(repository_root(), "launch",
                                                                                  "explore.launch"),
                                   time_limit_s=time_limit, launch_args=tuple(launch_args),
                                   died_grace_s=died_grace_s, sync=sync)
        self.directory = self.episode.directory(str(out_dir))
        self.summary = None
        self.error = None
        self.finished_wall = None
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        try:
            self.summary = run_episode(self.episode, self.config)
        except BaseException as error:  # reported by finish()
            self.error = error
        self.finished_wall = time.time()

    def start(self):
        os.environ.pop("PARTIAL_MAP_EPISODE_COMMAND", None)
        self._thread.start()
        return self

    def master_uri(self, timeout_s=60.0):
        deadline = time.monotonic() + timeout_s
        log = os.path.join(self.directory, "logs", LAUNCH_LOG)
        while time.monotonic() < deadline:
            try:
                uris = MASTER_LINE.findall(open(log).read())
            except OSError:
                uris = []
            if uris:
                return uris[-1]
            time.sleep(0.1)
        raise AssertionError("the episode's launch did not start within %.0f s" % timeout_s)

    def kill(self, node, at_sim_s, state=None, timeout_s=150.0):
        """SIGKILL `node` once /clock reaches at_sim_s (and /exploration/status is in `state`)."""
        uri = self.master_uri()
        address = uri.split("//", 1)[1].rsplit(":", 1)[0]   # the injector joins on the episode's address
        env = dict(os.environ, ROS_MASTER_URI=uri, ROS_IP=address, ROS_HOSTNAME=address,
                   ROS_LOG_DIR=os.path.join(self.directory, "logs", "fault_injector"))
        command = [sys.executable, KILL_NODE, node, "%.3f" % at_sim_s, "--timeout", str(timeout_s)]
        if state:
            command += ["--state", state]
        done = subprocess.run(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              timeout=timeout_s + 30)
        lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
        report = json.loads(lines[-1]) if lines else {"error": done.stdout[-2000:]}
        assert "error" not in report, "the fault was not injected: %s" % report["error"]
        print("fault suite: killed %s (pid %d) at %.2f simulated s" % (node, report["pid"], report["sim_time_s"]))
        return report

    def finish(self, timeout_s=240.0):
        self._thread.join(timeout_s)
        assert not self._thread.is_alive(), "the runner did not end the episode within %.0f s" % timeout_s
        if self.error is not None:
            raise self.error
        return self.summary

    def summary_on_disk(self):
        return results.read_summary(self.directory)

    def timeseries(self):
        return results.read_timeseries(self.directory)

    def goals(self):
        try:
            with open(os.path.join(self.directory, "goals.csv"), newline="") as handle:
                return list(csv.DictReader(handle))
        except OSError:
            return None

    def launch_output(self):
        try:
            return open(os.path.join(self.directory, "logs", LAUNCH_LOG), errors="replace").read()
        except OSError:
            return ""
