"""One experiment per results folder at a time: two sweeps in the same DIR would run (and overwrite)
the same episodes. An flock on DIR/.experiment.lock is released by the kernel if the process dies."""
import fcntl
import os


class FolderBusy(RuntimeError):
    pass


class ResultsLock:
    def __init__(self, out_dir):
        self.path = os.path.join(out_dir, ".experiment.lock")
        self.handle = None

    def __enter__(self):
        self.handle = open(self.path, "a+")
        try:
            fcntl.flock(self.handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            self.handle.seek(0)
            owner = self.handle.read().strip() or "unknown"
            self.handle.close()
            raise FolderBusy("another experiment (pid %s) is using %s" % (owner, os.path.dirname(self.path)))
        self.handle.seek(0)
        self.handle.truncate()
        self.handle.write(str(os.getpid()))
        self.handle.flush()
        return self

    def __exit__(self, *exc):
        fcntl.flock(self.handle, fcntl.LOCK_UN)
        self.handle.close()
        return False
