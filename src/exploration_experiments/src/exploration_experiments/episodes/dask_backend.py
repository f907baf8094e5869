"""Run a sweep's episodes on Dask: `experiment --cluster local:N` or `--scheduler tcp://HOST:PORT` (doc/interfaces.md).

Each episode is one task. The worker runs it exactly as the local pool does (EpisodeRun: own master on a
free port of a loopback address of its own, own ROS_LOG_DIR and ROS_HOME, every process marked and ended with it), but in a scratch
folder on its own machine, and returns the episode folder's files as bytes. Only the client writes into
--out, where a local run would, so no filesystem needs to be shared, and resume, summary.csv, the report
and the progress bar work as with the local pool. A worker that dies mid-episode loses nothing: the
scheduler runs the task again on another worker (distributed.scheduler.allowed-failures times), and the
dead worker's leftover processes are ended by the next task that starts on that machine.

distributed is imported inside the functions, so the local pool never needs it.
"""
import dataclasses
import os
import re
import shutil
import signal
import socket
import tempfile
import threading
import time
import uuid

from exploration_experiments.episodes import episode_results as results
from exploration_experiments.episodes.episode_runner import COMMAND_OVERRIDE_VARIABLE, EpisodeInterrupted, EpisodeRun
from exploration_experiments.episodes.episode_scheduler import SweepProgress, format_running_line, last_explored_pct
from exploration_experiments.episodes.process_cleanup import is_alive, processes_with_environment
from exploration_experiments.episodes.world_resolution import repository_root

# Every process of an attempt carries this marker (besides the runner's own per-launch token), so the
# processes a killed worker left behind can be found and ended later, from another worker process.
ATTEMPT_VARIABLE = "PARTIAL_MAP_DASK_ATTEMPT"
SCRATCH_PREFIX = "partial_map-dask-"
# Logs are the only files that can grow without bound (a node printing in a loop); the tail is what explains a crash.
MAX_LOG_BYTES = 32 * 1024 * 1024
# Retries of a task that raised (a worker without the workspace, a full disk); a dead worker is not counted
# here but in the scheduler's allowed-failures.
TASK_RETRIES = 2
CONNECT_TIMEOUT_S = 30
PLUGIN_NAME = "partial_map-episodes"
_CLUSTER = re.compile(r"^local:(\d+)$")
_SCHEDULER = re.compile(r"^(tcp|tls)://[^\s/:]+:\d+/?$")


class BackendError(Exception):
    """The cluster cannot be used (unreachable scheduler, a worker without the workspace): a one-line reason."""


class WorkerClosing(Exception):
    """The worker closed mid-episode (stopped, or its batch job ended): an error, so the task runs again."""


def parse_cluster(text):
    """`local:N` -> N (at least 1)."""
    match = _CLUSTER.match(text.strip())
    if not match or int(match.group(1)) < 1:
        raise ValueError("--cluster needs local:N with N >= 1 worker processes, got %r" % text)
    return int(match.group(1))


def parse_scheduler(text):
    """`tcp://HOST:PORT` (or tls://) -> the address as given."""
    text = text.strip()
    if not _SCHEDULER.match(text):
        raise ValueError("--scheduler needs tcp://HOST:PORT, got %r" % text)
    return text.rstrip("/")


# --------------------------------------------------------------------------------------------- worker side

def scratch_root():
    """Per-user scratch folder of this machine (TMPDIR is honoured, e.g. a Slurm job's local disk)."""
    return os.path.join(tempfile.gettempdir(), "%s%d" % (SCRATCH_PREFIX, os.getuid()))


def processes_with_attempt(attempt):
    return processes_with_environment(ATTEMPT_VARIABLE, attempt)


def end_attempt_processes(attempt, grace_s=3.0):
    """SIGTERM, then SIGKILL, every live process of one attempt; returns how many there were."""
    pids = [pid for pid in processes_with_attempt(attempt) if is_alive(pid)]
    for sig in (signal.SIGTERM, signal.SIGKILL):
        for pid in pids:
            try:
                os.kill(pid, sig)
            except (ProcessLookupError, PermissionError):
                pass
        deadline = time.monotonic() + grace_s
        while time.monotonic() < deadline and any(is_alive(pid) for pid in pids):
            time.sleep(0.05)
        pids = [pid for pid in pids if is_alive(pid)]
        if not pids:
            break
    return len(pids)


def sweep_stale_scratch(root=None):
    """End what attempts of dead worker processes on this machine left (processes, folders).

    A scratch folder is named <worker pid>-<attempt>; the worker is gone when that pid is. Returns the
    attempts swept.
    """
    root = root or scratch_root()
    try:
        names = os.listdir(root)
    except OSError:
        return []
    swept = []
    for name in names:
        pid, _, attempt = name.partition("-")
        if not pid.isdigit() or not attempt or is_alive(int(pid)):
            continue
        end_attempt_processes(attempt)
        shutil.rmtree(os.path.join(root, name), ignore_errors=True)
        swept.append(attempt)
    return swept


def check_worker_can_run(episode, config):
    """The worker must have the workspace at the client's path and a ROS shell (`source env.sh`)."""
    if os.environ.get(COMMAND_OVERRIDE_VARIABLE):
        return
    host = socket.gethostname()
    if not os.path.isfile(config.launch_file):
        raise BackendError("worker on %s has no %s: build the workspace at the same path there" %
                           (host, config.launch_file))
    if not os.path.exists(episode.world_path):
        raise BackendError("worker on %s has no world file %s" % (host, episode.world_path))
    if shutil.which("roslaunch") is None:
        raise BackendError("worker on %s finds no roslaunch: start it from a shell with `source env.sh`" % host)


def collect_files(directory):
    """The episode folder as data: {"files": {relpath: bytes}, "dirs": [relpath], "links": {relpath: target}}."""
    files, dirs, links = {}, [], {}
    for folder, subdirs, names in os.walk(directory):
        rel_folder = os.path.relpath(folder, directory)
        for sub in list(subdirs):
            path = os.path.join(folder, sub)
            rel = os.path.normpath(os.path.join(rel_folder, sub))
            if os.path.islink(path):
                subdirs.remove(sub)
                _add_link(links, rel, path, directory)
            else:
                dirs.append(rel)
        for name in names:
            path = os.path.join(folder, name)
            rel = os.path.normpath(os.path.join(rel_folder, name))
            if os.path.islink(path):
                _add_link(links, rel, path, directory)
            elif os.path.isfile(path):
                files[rel] = _read_capped(path, rel.startswith("logs" + os.sep))
    return {"files": files, "dirs": sorted(dirs), "links": links}


def _add_link(links, rel, path, directory):
    """Links inside the folder (roslaunch's logs/latest) are kept relative; others would dangle on the client."""
    target = os.readlink(path)
    absolute = os.path.normpath(os.path.join(os.path.dirname(path), target))
    if os.path.commonpath([absolute, os.path.abspath(directory)]) == os.path.abspath(directory):
        links[rel] = os.path.relpath(absolute, os.path.dirname(path))


def _read_capped(path, is_log):
    with open(path, "rb") as handle:
        if not is_log:
            return handle.read()
        handle.seek(0, os.SEEK_END)
        size = handle.tell()
        if size <= MAX_LOG_BYTES:
            handle.seek(0)
            return handle.read()
        handle.seek(size - MAX_LOG_BYTES)
        note = ("[the Dask backend kept the last %d of %d bytes]\n" % (MAX_LOG_BYTES, size)).encode()
        return note + handle.read()


# Attempts running in this worker process: attempt -> (stop event, finished event); the plugin's
# teardown stops them when the worker closes, so no episode outlives its worker.
_RUNNING = {}
_RUNNING_LOCK = threading.Lock()
_WORKER_CLOSING = threading.Event()


def run_episode_task(episode, config, topic):
    """The task: one episode in a scratch folder of this worker; returns its summary and files.

    When the task is cancelled (the sweep was stopped, or its client is gone) the episode is stopped and
    {"interrupted": True} returned, which nobody collects.
    """
    from distributed import get_worker
    worker = get_worker()
    key = worker.get_current_task()
    sweep_stale_scratch()
    check_worker_can_run(episode, config)
    attempt = uuid.uuid4().hex
    scratch = os.path.join(scratch_root(), "%d-%s" % (os.getpid(), attempt))
    os.makedirs(scratch)
    local = dataclasses.replace(config, out_dir=scratch, extra_env=dict(config.extra_env, **{ATTEMPT_VARIABLE: attempt}))
    run = EpisodeRun(episode, local)
    stop_event, finished = threading.Event(), threading.Event()
    with _RUNNING_LOCK:
        _RUNNING[attempt] = (stop_event, finished)
    watcher = threading.Thread(target=_watch, args=(worker, key, run, topic, stop_event, finished),
                               name="episode-watch", daemon=True)
    watcher.start()
    try:
        try:
            summary = run.run(stop_event)
        except EpisodeInterrupted:
            if _WORKER_CLOSING.is_set():
                raise WorkerClosing("the worker on %s closed mid-episode" % socket.gethostname())
            return {"interrupted": True}
        payload = collect_files(run.directory)
        payload.update(summary=summary, host=socket.gethostname())
        return payload
    finally:
        finished.set()
        watcher.join(5.0)
        end_attempt_processes(attempt)   # the runner ended its launch; this is for anything it missed
        shutil.rmtree(scratch, ignore_errors=True)
        with _RUNNING_LOCK:
            _RUNNING.pop(attempt, None)


def _watch(worker, key, run, topic, stop_event, finished, poll_s=0.5, report_s=5.0):
    """Stop the episode when its task is cancelled; report its progress for the client's live line."""
    last_report = None
    while True:
        now = time.monotonic()
        if last_report is None or now - last_report >= report_s:
            last_report = now
            try:
                worker.log_event(topic, {"key": run.episode.key, "elapsed": run.elapsed(),
                                         "pct": last_explored_pct(run.directory), "host": socket.gethostname()})
            except Exception:   # progress is cosmetic
                pass
        if finished.wait(poll_s):
            return
        if _cancelled(worker, key):
            stop_event.set()
            return


def _cancelled(worker, key):
    # Read from another thread than the worker's event loop: one dict lookup and one attribute, no iteration.
    state = worker.state.tasks.get(key)
    return state is None or state.state in ("cancelled", "released", "forgotten")


def running_attempts(dask_worker=None):
    """How many episodes this worker process is running (the client asks through client.run)."""
    with _RUNNING_LOCK:
        return len(_RUNNING)


def stop_running_attempts():
    """Stop this worker process's episodes (it is closing); returns their finished events."""
    _WORKER_CLOSING.set()
    with _RUNNING_LOCK:
        running = list(_RUNNING.values())
    for stop_event, _ in running:
        stop_event.set()
    return [finished for _, finished in running]


# --------------------------------------------------------------------------------------------- client side


def write_episode_folder(directory, payload):
    """Write a worker's episode folder where a local run would; summary.json last and atomically, so an
    interrupted write is not taken for a finished episode (the resume rule)."""
    if os.path.isdir(directory):
        shutil.rmtree(directory)   # what an interrupted attempt left
    os.makedirs(directory)
    for rel in payload["dirs"]:
        os.makedirs(_inside(directory, rel), exist_ok=True)
    for rel, data in sorted(payload["files"].items()):
        if rel == results.SUMMARY_FILE:
            continue
        path = _inside(directory, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "wb") as handle:
            handle.write(data)
    for rel, target in payload.get("links", {}).items():
        os.symlink(target, _inside(directory, rel))
    summary = payload["files"].get(results.SUMMARY_FILE)
    if summary is None:
        results.write_json_atomic(results.summary_path(directory), payload["summary"])
        return
    tmp = os.path.join(directory, ".summary.json.tmp")
    with open(tmp, "wb") as handle:
        handle.write(summary)
    os.replace(tmp, results.summary_path(directory))


def _inside(directory, rel):
    path = os.path.normpath(os.path.join(directory, rel))
    if os.path.isabs(rel) or os.path.commonpath([path, directory]) != directory:
        raise ValueError("a worker returned a path outside the episode folder: %r" % rel)
    return path


class DaskBackend:
    """A Dask client for one sweep: a LocalCluster of `local_workers` single-threaded worker processes on
    127.0.0.1 (dashboard off), or the running cluster at `scheduler`. Use as a context manager."""

    def __init__(self, local_workers=None, scheduler=None, connect_timeout_s=CONNECT_TIMEOUT_S):
        if bool(local_workers) == bool(scheduler):
            raise ValueError("give either local_workers or scheduler")
        self.local_workers = local_workers
        self.scheduler = scheduler
        self.connect_timeout_s = connect_timeout_s
        self.cluster = None
        self.client = None
        self.hosts = set()

    def __enter__(self):
        import distributed
        try:
            if self.local_workers:
                self.cluster = distributed.LocalCluster(
                    n_workers=self.local_workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                    protocol="tcp://", dashboard_address=None, worker_dashboard_address=None)
                self.client = distributed.Client(self.cluster, timeout=self.connect_timeout_s)
            else:
                self.client = distributed.Client(self.scheduler, timeout=self.connect_timeout_s)
            self._register_plugin()
        except (OSError, TimeoutError) as error:
            self.__exit__(None, None, None)
            raise BackendError("cannot reach the Dask scheduler at %s: %s" % (self.scheduler or "local", error))
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    def _register_plugin(self):
        from exploration_experiments.episodes.dask_worker_plugin import EpisodeWorkerPlugin
        try:
            self.client.register_plugin(EpisodeWorkerPlugin(survive_ctrl_c=bool(self.local_workers)),
                                        name=PLUGIN_NAME)
        except Exception as error:   # the scheduler relays a worker's error as a plain Exception
            try:   # or workers that join later would fail the same way
                self.client.unregister_worker_plugin(PLUGIN_NAME)
            except Exception:
                pass
            raise BackendError("a Dask worker cannot load the runner (%s); start every worker from a shell with "
                               "`source env.sh` of a workspace built at %s" % (error, repository_root()))

    def __exit__(self, *exc):
        if self.client is not None:
            self.client.close()
            self.client = None
        if self.cluster is not None:
            self.cluster.close()
            self.cluster = None
        return False

    def threads(self):
        """Episodes that can run at once now (worker threads; a cluster may still be growing)."""
        return sum(self.client.nthreads().values())

    def describe(self):
        """The backend as invocations.jsonl records it."""
        import distributed
        record = {"kind": "dask", "dask": distributed.__version__}
        if self.local_workers:
            record["cluster"] = "local:%d" % self.local_workers
        if self.client is not None:
            record["scheduler"] = self.client.scheduler.address
            record["workers"] = len(self.client.nthreads())
            record["threads"] = self.threads()
        elif self.scheduler:
            record["scheduler"] = self.scheduler
        if self.hosts:
            record["hosts"] = sorted(self.hosts)
        return record

    def text(self):
        where = "local:%d" % self.local_workers if self.local_workers else self.scheduler
        threads = self.threads()
        return "on Dask %s (%s)" % (where, "%d worker threads now" % threads if threads else
                                    "no workers yet: the episodes wait for them")

    def run_all(self, episodes, config, on_result=None, on_failure=None, show_progress=True, stream=None,
                retries=TASK_RETRIES, drain_s=60.0):
        """Run every episode as a task; returns {episode.key: summary}. A task that fails for good (raised
        after its retries, or killed allowed-failures workers) is passed to on_failure(episode, error) and
        left unrecorded. Ctrl-C stops the running episodes on their workers and leaves them unrecorded."""
        client = self.client
        sweep_id = uuid.uuid4().hex[:12]
        topic = "partial_map-progress-" + sweep_id
        live, lock = {}, threading.Lock()

        def on_progress(event):
            message = event[1]
            with lock:
                live[message["key"]] = (message, time.monotonic())

        client.subscribe_topic(topic, on_progress)
        pending = {}
        for episode in episodes:
            future = client.submit(run_episode_task, episode, config, topic, pure=False,
                                   retries=retries, key="episode-%s-%s" % (sweep_id, episode.key))
            pending[future] = episode
        summaries = {}
        progress = SweepProgress(len(episodes), show_progress, stream)
        try:
            while pending:
                done = [future for future in pending if future.done()]
                for future in done:
                    episode = pending.pop(future)
                    self._collect(future, episode, config, summaries, progress, on_result, on_failure)
                    with lock:
                        live.pop(episode.key, None)
                progress.set_line(self._running_line(live, lock))
                if not done:
                    time.sleep(0.5)
        except BaseException:
            # Ctrl-C (or a bug): cancelled tasks stop their episodes within a second; wait until the workers
            # have ended them, so none outlives the sweep (a local cluster is closed right after).
            client.cancel(list(pending))
            self._wait_for_idle_workers(drain_s)
            raise
        finally:
            client.unsubscribe_topic(topic)
            progress.close()
        return summaries

    def _wait_for_idle_workers(self, timeout_s):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            try:
                counts = self.client.run(running_attempts, on_error="return")
            except Exception:   # the cluster is going away: nothing left to wait for
                return
            if not any(isinstance(n, int) and n > 0 for n in counts.values()):
                return
            time.sleep(0.3)

    def _collect(self, future, episode, config, summaries, progress, on_result, on_failure):
        payload = future.result() if future.status == "finished" else None
        error = future.exception() if future.status == "error" else None
        future.release()
        if payload is None or payload.get("interrupted"):
            reason = ("%s: %s" % (type(error).__name__, error) if error is not None else
                      "the task was cancelled on its worker" if payload else "task %s" % future.status)
            progress.write("not run: %s (%s); left unrecorded, so running the command again runs it"
                           % (episode.key, reason))
            if on_failure:
                on_failure(episode, reason)
            return
        write_episode_folder(episode.directory(config.out_dir), payload)
        self.hosts.add(payload["host"])
        summary = payload["summary"]
        summaries[episode.key] = summary
        progress.record(episode, summary)
        if on_result:
            on_result(episode, summary)

    @staticmethod
    def _running_line(live, lock, stale_s=30.0):
        now = time.monotonic()
        with lock:
            entries = [(message, seen) for message, seen in live.values() if now - seen < stale_s]
        return format_running_line([("%s@%s" % (message["key"], message["host"]), message["elapsed"] + now - seen,
                                     message["pct"]) for message, seen in sorted(entries, key=lambda e: e[0]["key"])])
