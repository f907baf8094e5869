"""The exploration profile an episode ran (partial_map's config/profiles/NAME/exploration.yaml, chosen
by explore.launch's `profile:=NAME`), read back for the parameters the reports need."""
import os

import yaml

DEFAULT_PROFILE = "default"
GAIN_FLOOR_KEY = "gain_normalization_floor"
NODE_DEFAULT_GAIN_FLOOR = 10.0  # exploration_node's default when a profile does not set it


def profile_name(launch_args):
    """The value of the last `profile:=NAME` among explore.launch arguments, else "default"."""
    name = DEFAULT_PROFILE
    for arg in launch_args or ():
        key, sep, value = arg.partition(":=")
        if sep and key.strip() == "profile" and value.strip():
            name = value.strip()
    return name


def profiles_dir():
    """partial_map's config/profiles folder (rospkg; next to this package in a source checkout)."""
    try:
        import rospkg
        return os.path.join(rospkg.RosPack().get_path("partial_map"), "config", "profiles")
    except Exception:  # rospkg missing or partial_map not on ROS_PACKAGE_PATH
        here = os.path.dirname(os.path.abspath(__file__))
        return os.path.normpath(os.path.join(here, "..", "..", "..", "..", "partial_map", "config", "profiles"))


def gain_floor(launch_args, directory=None):
    """Eq. 4.3's normalisation floor (m^2) of the profile in `launch_args`; ValueError naming the file
    when the profile does not exist or its YAML is unreadable."""
    name = profile_name(launch_args)
    path = os.path.join(directory or profiles_dir(), name, "exploration.yaml")
    try:
        with open(path) as f:
            values = yaml.safe_load(f) or {}
    except OSError as error:
        raise ValueError("exploration profile %r: cannot read %s (%s)" % (name, path, error.strerror))
    except yaml.YAMLError as error:
        raise ValueError("exploration profile %r: %s is not valid YAML (%s)" % (name, path, str(error).splitlines()[0]))
    if not isinstance(values, dict):
        raise ValueError("exploration profile %r: %s is not a mapping" % (name, path))
    return float(values.get(GAIN_FLOOR_KEY, NODE_DEFAULT_GAIN_FLOOR))
