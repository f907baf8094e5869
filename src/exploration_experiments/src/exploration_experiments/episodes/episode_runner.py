"""Run one episode as an isolated ROS graph: own loopback address in 127.0.0.0/8 that every node and
the master bind to (doc/loopback_only.md), own master on a free port of it, own ROS_LOG_DIR and ROS_HOME, the whole stack started by launch/explore.launch, stopped by
process group on completion, crash, hang or timeout. Results land in the episode folder.
"""
import os
import re
import shlex
import shutil
import socket
import subprocess
import threading
import time
import uuid
from dataclasses import dataclass, field

from exploration_experiments.episodes import episode_results as results
from exploration_experiments.episodes.exploration_profile import gain_floor
from exploration_experiments.episodes.loopback_bind import preload_environment
from exploration_experiments.episodes.loopback_port import free_loopback_address, free_loopback_port
from exploration_experiments.reports.decision_table import write_decision_table
from exploration_experiments.episodes.process_cleanup import (EPISODE_DIR_VARIABLE, EPISODE_MARKER_VARIABLE, end_leftovers,
                                                              stop_episode, sweep)

# Tests replace the launch with a small script (never set it for real experiments):
# the value is split like a shell command and receives the same name:=value arguments.
COMMAND_OVERRIDE_VARIABLE = "PARTIAL_MAP_EPISODE_COMMAND"
WALL_TIMEOUT_VARIABLE = "PARTIAL_MAP_WALL_TIMEOUT_S"
DIED_LINE = re.compile(r"^.*(process has died|has died!).*$", re.MULTILINE)
PORT_IN_USE = re.compile(r"Address already in use|Unable to start XML-RPC server|port .* in use", re.I)
LAUNCH_LOG = "launch.log"
# The launch log's first line of an attempt names the episode's master (the fault suite's injector
# joins the graph through it).
MASTER_LINE_PREFIX = "# ROS_MASTER_URI="
PROGRESS_FILE = "progress.json"   # latest /exploration/status, kept by map_snapshots
# Present while a runner works on the episode, removed once it has recorded the result: a summary.json
# beside it was written without the runner (an episode left running by a runner killed with SIGKILL
# finished on its own), so the episode counts as unfinished and runs again (is_finished).
ATTEMPT_FILE = "attempt.json"


@dataclass
class RunnerConfig:
    out_dir: str
    launch_file: str
    time_limit_s: float
    start: str = None                 # "X,Y,YAW" in the world frame, or None for the world's pose
    sync: bool = True                 # doc/thesis_choices.md item 7: experiments default to sync mode
    wall_timeout_s: float = None      # None: derived from the simulated time limit
    stall_timeout_s: float = 300.0    # no new timeseries row / launch output for this long = hung
    died_grace_s: float = 20.0        # after a node dies, wait this long for the navigator's summary or a new row
    poll_s: float = 0.25
    snapshots: bool = False           # also run map_snapshots in the episode's graph (Figs 6.38/6.39 maps)
    port_retries: int = 3
    extra_env: dict = field(default_factory=dict)
    launch_args: tuple = ()           # extra NAME:=VALUE arguments for explore.launch (--launch-arg)

    def effective_wall_timeout(self):
        if self.wall_timeout_s is not None:
            return self.wall_timeout_s
        override = os.environ.get(WALL_TIMEOUT_VARIABLE)
        if override:
            return float(override)
        # Generous: the simulator runs faster than real time; the stall watchdog catches hangs sooner.
        return 120.0 + float(self.time_limit_s)


def launch_arguments(episode, episode_dir, config):
    args = ["world:=" + episode.world_path,
            "strategy:=" + episode.strategy,
            "alpha:=%r" % float(episode.alpha),
            "seed:=%d" % episode.seed,
            "results_dir:=" + episode_dir,
            "time_limit:=%g" % float(config.time_limit_s),
            "sync:=" + ("true" if config.sync else "false")]
    if config.start:
        args.append("start:=" + config.start)
    # In lockstep (sync) a run is the same at any speed, so it goes as fast as the slowest node allows;
    # a --launch-arg real_time_factor:=F still caps it.
    if config.sync and not any(a.startswith("real_time_factor:=") for a in config.launch_args):
        args.append("real_time_factor:=0")
    return args + list(config.launch_args)


def episode_command(episode, episode_dir, config, port):
    override = os.environ.get(COMMAND_OVERRIDE_VARIABLE)
    if override:
        return shlex.split(override) + launch_arguments(episode, episode_dir, config)
    # -p: roslaunch starts the master itself on this port (ROS_MASTER_URI points there).
    return ["roslaunch", "-p", str(port), config.launch_file] + launch_arguments(episode, episode_dir, config)


def episode_environment(port, episode_dir, token, extra=None, address="127.0.0.1"):
    """The environment of an episode's processes: its graph on `address` (a loopback address; rospy and
    the master bind to ROS_IP, roscpp's servers through the loopback_bind preload, doc/loopback_only.md)."""
    env = dict(os.environ)
    env[EPISODE_DIR_VARIABLE] = os.path.abspath(episode_dir)
    env.update(preload_environment(env))
    env.update({
        "ROS_MASTER_URI": "http://%s:%d" % (address, port),
        "ROS_IP": address,
        "ROS_HOSTNAME": address,
        "ROS_LOG_DIR": os.path.join(episode_dir, "logs"),
        "ROS_HOME": os.path.join(episode_dir, "ros_home"),
        "PYTHONUNBUFFERED": "1",
        EPISODE_MARKER_VARIABLE: token,
    })
    env.pop("ROS_NAMESPACE", None)
    env.update(extra or {})
    return env


def prepare_directory(episode_dir):
    """Clear what an interrupted attempt left (no valid summary), so its rows do not mix with the new run;
    first end that attempt's processes if its runner was killed before it could."""
    end_leftovers(episode_dir)
    if os.path.isdir(episode_dir):
        shutil.rmtree(episode_dir)
    os.makedirs(os.path.join(episode_dir, "logs"))
    os.makedirs(os.path.join(episode_dir, "ros_home"))


def wait_for_master(uri, timeout_s):
    """True once something listens at the master URI's port (then the caller goes on either way)."""
    host, _, port = uri.split("//", 1)[-1].rstrip("/").rpartition(":")
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            with socket.create_connection((host, int(port)), timeout=1.0):
                return True
        except OSError:
            time.sleep(0.1)
    return False


class EpisodeInterrupted(Exception):
    """The sweep was stopped by the user; the episode is left unrecorded so a resume reruns it."""


class EpisodeRun:
    """One attempt: start the launch, watch it, stop it, write summary.json."""

    def __init__(self, episode, config):
        self.episode = episode
        self.config = config
        self.directory = episode.directory(config.out_dir)
        self.started_at = None
        self._snapshot_process = None

    def run(self, stop_event=None):
        stop_event = stop_event or threading.Event()
        prepare_directory(self.directory)
        results.write_json_atomic(os.path.join(self.directory, ATTEMPT_FILE), {"runner_pid": os.getpid()})
        self.started_at = time.monotonic()
        for attempt in range(self.config.port_retries):
            address = free_loopback_address()
            port = free_loopback_port(address)
            outcome = self._attempt(address, port, stop_event)
            if outcome != "port_in_use":
                return outcome
        return self._record_crash("the ROS master could not bind a free port after %d tries"
                                  % self.config.port_retries)

    def elapsed(self):
        return time.monotonic() - self.started_at if self.started_at else 0.0

    def _attempt(self, address, port, stop_event):
        token = uuid.uuid4().hex
        log_path = os.path.join(self.directory, "logs", LAUNCH_LOG)
        command = episode_command(self.episode, self.directory, self.config, port)
        env = episode_environment(port, self.directory, token, self.config.extra_env, address=address)
        with open(log_path, "ab") as log:
            log.write((MASTER_LINE_PREFIX + env["ROS_MASTER_URI"] + "\n").encode())
            log.write(("$ " + " ".join(shlex.quote(part) for part in command) + "\n").encode())
            log.flush()
            try:
                popen = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                         env=env, cwd=self.directory, start_new_session=True)
            except OSError as error:
                return self._record_crash("cannot start %s: %s" % (command[0], error))
        if self.config.snapshots and not os.environ.get(COMMAND_OVERRIDE_VARIABLE):
            self._start_snapshot_node(env)
        try:
            return self._watch(popen, token, log_path, stop_event)
        finally:
            if popen.poll() is None:
                stop_episode(popen, token)
            sweep(token)
            if self._snapshot_process is not None:
                try:
                    self._snapshot_process.wait(timeout=5)   # reap it (the sweep ended it)
                except subprocess.TimeoutExpired:
                    self._snapshot_process.kill()
                self._snapshot_process = None

    master_wait_s = 20.0

    def _start_snapshot_node(self, env):
        """map_snapshots in the same graph; it carries the episode's marker, so the sweep ends it too.

        It starts once the episode's master accepts connections: rospy sets a node's private parameters
        (_out_dir:=...) without retrying, so a map_snapshots started before rosmaster is up dies and the
        episode has no snapshots (seen on loaded Dask workers, where rosmaster took 2 s to come up)."""
        wait_for_master(env["ROS_MASTER_URI"], self.master_wait_s)
        command = ["rosrun", "exploration_experiments", "map_snapshots",
                   "_out_dir:=" + os.path.join(self.directory, "snapshots"),
                   "_progress_file:=" + os.path.join(self.directory, PROGRESS_FILE)]
        with open(os.path.join(self.directory, "logs", "map_snapshots.log"), "ab") as log:
            try:
                self._snapshot_process = subprocess.Popen(
                    command, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env,
                    cwd=self.directory, start_new_session=True)
            except OSError as error:   # no snapshots is not worth failing the episode
                log.write(("cannot start map_snapshots: %s\n" % error).encode())

    def _watch(self, popen, token, log_path, stop_event):
        wall_timeout = self.config.effective_wall_timeout()
        died_at = None
        last_change = results_change = time.monotonic()
        last_signature = None
        while True:
            if stop_event.is_set():
                stop_episode(popen, token)
                # The navigator writes a `crashed` summary when it is stopped; a resume would take it
                # for this episode's result.
                if os.path.exists(results.summary_path(self.directory)):
                    os.remove(results.summary_path(self.directory))
                raise EpisodeInterrupted(self.episode.key)
            summary = results.read_summary(self.directory)
            if summary is not None:
                # The navigator is done; give roslaunch a moment to exit by itself (required node).
                deadline = time.monotonic() + 5.0
                while popen.poll() is None and time.monotonic() < deadline:
                    time.sleep(0.1)
                if popen.poll() is None:
                    stop_episode(popen, token)
                return self._record_finished(summary)
            code = popen.poll()
            if code is not None:
                time.sleep(0.5)   # the summary may land just as the launch exits
                summary = results.read_summary(self.directory)
                if summary is not None:
                    return self._record_finished(summary)
                output = _read_tail(log_path)
                if time.monotonic() - self.started_at < 30.0 and PORT_IN_USE.search(output):
                    return "port_in_use"
                return self._record_crash("launch exited with status %d before writing summary.json%s"
                                          % (code, _died_suffix(output)))
            now = time.monotonic()
            signature = _progress_signature(self.directory, log_path)
            if signature != last_signature:
                if last_signature is None or signature[:-1] != last_signature[:-1]:
                    results_change = now
                last_signature, last_change = signature, now
            if died_at is None and unrecovered_deaths(_read_tail(log_path)):
                died_at = now
            # A node that died without the run stopping (map_analyzer: the layout strategies fall back,
            # README "Failure behaviour") is no crash while the navigator's rows keep coming.
            if died_at is not None and now - max(died_at, results_change) > self.config.died_grace_s:
                stop_episode(popen, token)
                return self._record_crash("a node died and no summary followed within %.0f s%s"
                                          % (self.config.died_grace_s, _died_suffix(_read_tail(log_path))))
            if now - self.started_at > wall_timeout:
                stop_episode(popen, token)
                return self._record_crash("wall-clock timeout after %.0f s" % wall_timeout)
            has_progress = any(os.path.exists(path) for path in _progress_paths(self.directory))
            if has_progress and now - last_change > self.config.stall_timeout_s:
                stop_episode(popen, token)
                return self._record_crash("no progress (timeseries, status and launch output unchanged) for %.0f s"
                                          % self.config.stall_timeout_s)
            time.sleep(self.config.poll_s)

    def _record_finished(self, summary):
        final = results.finalize_summary(self.episode, summary, self.elapsed(), self._log_dir())
        if final.get("termination") == "crashed" and not final.get("crash_reason"):
            # The navigator wrote it when the launch was ended (a required node died, doc/interfaces.md):
            # say which, from the launch output.
            reason = _died_suffix(_read_tail(os.path.join(self.directory, "logs", LAUNCH_LOG)))
            final["crash_reason"] = "the navigator was stopped before the run ended" + reason
        results.write_json_atomic(results.summary_path(self.directory), final)
        # Eq. 4.3's floor of the profile the episode ran (config/profiles of partial_map); the episode
        # could not have started with a profile that does not exist.
        floor = gain_floor(self.config.launch_args)
        write_decision_table(self.directory, self.episode.world_path, float(self.episode.alpha), floor)
        self._recorded()
        return final

    def _record_crash(self, reason):
        rows = results.read_timeseries(self.directory)
        final = results.crashed_summary(self.episode, rows, reason, self.elapsed(), self._log_dir())
        results.write_json_atomic(results.summary_path(self.directory), final)
        self._recorded()
        return final

    def _recorded(self):
        try:
            os.remove(os.path.join(self.directory, ATTEMPT_FILE))
        except FileNotFoundError:
            pass

    def _log_dir(self):
        return os.path.relpath(os.path.join(self.directory, "logs"), self.config.out_dir)


def _progress_paths(directory):
    return (results.timeseries_path(directory), os.path.join(directory, PROGRESS_FILE))


def _progress_signature(directory, log_path):
    signature = []
    for path in _progress_paths(directory) + (log_path,):
        try:
            stat = os.stat(path)
            signature.append((stat.st_size, stat.st_mtime_ns))
        except OSError:
            signature.append(None)
    return tuple(signature)


def _read_tail(path, size=65536):
    try:
        with open(path, "rb") as handle:
            handle.seek(0, os.SEEK_END)
            handle.seek(max(0, handle.tell() - size))
            return handle.read().decode("utf-8", "replace")
    except OSError:
        return ""


RESTARTING_LINE = re.compile(r"^\[([^\]\s]+)\] restarting process", re.MULTILINE)
NODE_LABEL = re.compile(r"\[([^\]\s]+)\]")


def unrecovered_deaths(output):
    """The launch output's "process has died" lines, less those roslaunch followed with "restarting
    process" for the same node (respawn="true" in explore.launch: the stack goes on, README "Failure
    behaviour")."""
    output = ANSI_ESCAPE.sub("", output)
    deaths = []
    for match in DIED_LINE.finditer(output):
        label = NODE_LABEL.search(match.group(0))
        restarted = label and any(r.group(1) == label.group(1) and r.start() > match.start()
                                  for r in RESTARTING_LINE.finditer(output))
        if not restarted:
            deaths.append(match.group(0).strip().lstrip("="))
    return deaths


ANSI_ESCAPE = re.compile(r"\x1b\[[0-9;]*[A-Za-z]|\x1b\][^\x07]*\x07")
ERROR_LINE = re.compile(r"^.*(Exception|ERROR|Error:|error:).*$", re.MULTILINE)


def _died_suffix(output):
    """The launch output's own account of the failure: died nodes, else its last error line."""
    output = ANSI_ESCAPE.sub("", output)
    died = unrecovered_deaths(output)
    if died:
        return "; " + " | ".join(died[-3:])
    errors = [match.group(0).strip() for match in ERROR_LINE.finditer(output)]
    return ("; " + errors[-1][:300]) if errors else ""


def run_episode(episode, config, stop_event=None):
    """Run (or rerun) one episode and return its final summary dict."""
    return EpisodeRun(episode, config).run(stop_event)


def is_finished(episode, out_dir):
    """Resume rule: an episode with a readable summary.json is done (crashed ones included), unless no
    runner recorded it (ATTEMPT_FILE still there)."""
    directory = episode.directory(out_dir)
    return results.read_summary(directory) is not None and not os.path.exists(os.path.join(directory, ATTEMPT_FILE))
