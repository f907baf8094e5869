"""Sizes of the files an episode logs into (ROS_LOG_DIR, ROS_HOME, launch output), for the soak's
bound on log growth."""
import os


def file_sizes(*roots):
    """{path relative to its root's parent: bytes} of every file under the roots (missing roots skipped)."""
    out = {}
    for root in roots:
        base = os.path.dirname(os.path.abspath(root))
        for directory, _, names in os.walk(root):
            for name in names:
                path = os.path.join(directory, name)
                try:
                    out[os.path.relpath(path, base)] = os.path.getsize(path)
                except OSError:
                    continue
    return out
