"""Resolve the --worlds argument (doc/interfaces.md): a bundled name, a Stage .world path or a map_server .yaml path."""
import os
import re

BUNDLED_NAME = re.compile(r"^[A-Za-z0-9_\-]+$")


def repository_root():
    """The catkin source space holding launch/ and worlds/.

    env.sh exports EXPLORE_WS; otherwise the package's location (<root>/src/exploration_experiments) tells it.
    """
    root = os.environ.get("EXPLORE_WS")
    if root and os.path.isdir(os.path.join(root, "worlds")):
        return os.path.abspath(root)
    # This file is <root>/src/exploration_experiments/src/exploration_experiments/episodes/world_resolution.py.
    here = os.path.dirname(os.path.abspath(__file__))
    candidate = os.path.abspath(os.path.join(here, "..", "..", "..", "..", ".."))
    if os.path.isdir(os.path.join(candidate, "launch")) or os.path.isdir(os.path.join(candidate, "worlds")):
        return candidate
    try:
        import rospkg
        return os.path.abspath(os.path.join(rospkg.RosPack().get_path("exploration_experiments"), "..", ".."))
    except Exception:  # rospkg missing or package not on ROS_PACKAGE_PATH
        return os.path.abspath(root) if root else os.getcwd()


def resolve_world(spec, root=None):
    """Return (key, absolute path); the key names the results folder.

    Raises ValueError with a one-line reason when the world cannot be found.
    """
    spec = spec.strip()
    if not spec:
        raise ValueError("empty world name")
    if spec.endswith(".world") or spec.endswith(".yaml") or os.sep in spec:
        path = os.path.abspath(os.path.expanduser(spec))
        if not (path.endswith(".world") or path.endswith(".yaml")):
            raise ValueError("world %r: expected a bundled name, a .world or a .yaml file" % spec)
        if not os.path.isfile(path):
            raise ValueError("world file %s does not exist" % path)
        return os.path.splitext(os.path.basename(path))[0], path
    if not BUNDLED_NAME.match(spec):
        raise ValueError("world %r: a bundled name has only letters, digits, '_' and '-'" % spec)
    root = root or repository_root()
    path = os.path.join(root, "worlds", spec, spec + ".world")
    if not os.path.isfile(path):
        available = bundled_worlds(root)
        raise ValueError("no bundled world %r (looked for %s); bundled: %s"
                         % (spec, path, ", ".join(available) if available else "none"))
    return spec, path


def bundled_worlds(root=None):
    root = root or repository_root()
    folder = os.path.join(root, "worlds")
    if not os.path.isdir(folder):
        return []
    return sorted(name for name in os.listdir(folder)
                  if os.path.isfile(os.path.join(folder, name, name + ".world")))


def resolve_worlds(text, root=None):
    """Comma-separated list -> list of (key, path)."""
    return [resolve_world(part, root) for part in text.split(",") if part.strip()]
