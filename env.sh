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
# Minimal containers often cannot resolve their own hostname (ROS_ON_DEBIAN P6).
export ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
export EXPLORE_WS="$_ws"
unset _ws
