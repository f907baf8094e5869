"""Where the loopback_bind preload library is, and the LD_PRELOAD that adds it to an environment: with
it, roscpp's servers bind to the episode's ROS_HOSTNAME address like rospy's (doc/loopback_only.md)."""
import os

from exploration_experiments.episodes.world_resolution import repository_root

LIBRARY = "libloopback_bind.so"


def library_path(environ=None):
    """The built library: from LD_LIBRARY_PATH (devel/setup.bash puts devel/lib there), else the
    workspace's devel/lib; None when it is not built."""
    environ = os.environ if environ is None else environ
    folders = [f for f in environ.get("LD_LIBRARY_PATH", "").split(":") if f]
    folders.append(os.path.join(repository_root(), "devel", "lib"))
    for folder in folders:
        path = os.path.join(folder, LIBRARY)
        if os.path.isfile(path):
            return os.path.abspath(path)
    return None


def preload_environment(environ):
    """{"LD_PRELOAD": ...} with the library added once to what environ preloads ({} if not built)."""
    path = library_path(environ)
    if path is None:
        return {}
    present = [p for p in environ.get("LD_PRELOAD", "").replace(" ", ":").split(":") if p]
    if any(os.path.basename(p) == LIBRARY for p in present):
        return {"LD_PRELOAD": ":".join(present)}
    return {"LD_PRELOAD": ":".join(present + [path])}
