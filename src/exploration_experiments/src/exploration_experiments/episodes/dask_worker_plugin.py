"""The worker plugin of the Dask backend (its own module: it imports distributed, dask_backend does not)."""
import asyncio
import signal
import threading
import time

from distributed.diagnostics.plugin import WorkerPlugin

from exploration_experiments.episodes import dask_backend


def _do_nothing(signum, frame):
    pass


class EpisodeWorkerPlugin(WorkerPlugin):
    """On every worker, now and after a restart: end what a dead worker left on this machine; when the
    worker closes, stop its episodes first, so none outlives it."""

    name = dask_backend.PLUGIN_NAME

    def __init__(self, survive_ctrl_c=False):
        self.survive_ctrl_c = survive_ctrl_c

    def setup(self, worker):
        # Ctrl-C in a terminal reaches the whole foreground process group, so the local cluster's worker
        # processes too; they must live on until the client has stopped their episodes. A handler, not
        # SIG_IGN: an ignored SIGINT would be inherited by roslaunch, whose clean shutdown is SIGINT.
        if self.survive_ctrl_c and threading.current_thread() is threading.main_thread():
            signal.signal(signal.SIGINT, _do_nothing)
        dask_backend.sweep_stale_scratch()

    async def teardown(self, worker):
        finished = dask_backend.stop_running_attempts()
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline and not all(event.is_set() for event in finished):
            await asyncio.sleep(0.1)
