# Source me (bash): Debian's ROS 1, the workspace's virtual environment and the
# built workspace. Run setup/install.sh first.
_ws="$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")" && pwd)"
if [ ! -f "$_ws/devel/setup.bash" ]; then
  echo "env.sh: $_ws/devel/setup.bash is missing; run bash $_ws/setup/install.sh first" >&2
  return 1 2>/dev/null || exit 1
fi
# shellcheck disable=SC1091
source "$_ws/devel/setup.bash"
# The venv first on PATH, so python3 is Debian's interpreter (not pyenv's) with our PyPI packages.
export VIRTUAL_ENV="$_ws/.venv"
export PATH="$_ws/.venv/bin:$PATH"
# Minimal containers often cannot resolve their own hostname (ROS_ON_DEBIAN P6); localhost also keeps
# the graph on loopback: ROS 1 has no authentication (doc/loopback_only.md).
export ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
# roscpp's XML-RPC server binds 0.0.0.0 whatever ROS_HOSTNAME says; the preload moves it (and every
# other wildcard bind of a process) to the ROS_HOSTNAME address when that is a loopback one.
_preload="$_ws/devel/lib/libloopback_bind.so"
if [ -f "$_preload" ]; then
  case ":${LD_PRELOAD:-}:" in
    *":$_preload:"*) ;;
    *) export LD_PRELOAD="${LD_PRELOAD:+$LD_PRELOAD:}$_preload" ;;
  esac
fi
unset _preload
export EXPLORE_WS="$_ws"
unset _ws
