#!/usr/bin/env bash
# Idempotent set-up of the workspace on Debian 12: Debian packages, the Python
# virtual environment and the catkin build. Safe to run again: it only does
# what is missing (a second run with nothing changed is a no-op build).
set -eo pipefail
WS="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$WS"
log() { printf '[setup] %s\n' "$*"; }

# 1. Debian packages (ROS 1 from Debian lives in /usr; there is no /opt/ros).
mapfile -t PKGS < <(grep -vE '^\s*(#|$)' setup/debian-packages.txt)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing ${#missing[@]} Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# 2. Virtual environment from Debian's Python, seeing Debian's site-packages.
if [ ! -x .venv/bin/python3 ] || ! .venv/bin/python3 -c 'import rospy' 2>/dev/null; then
  log "creating .venv from /usr/bin/python3"
  rm -rf .venv
  /usr/bin/python3 -m venv --system-site-packages .venv
fi
touch .venv/CATKIN_IGNORE
stamp=.venv/.requirements.sha
want=$(cat setup/requirements.txt setup/constraints.txt | sha256sum | cut -d' ' -f1)
if [ "$(cat $stamp 2>/dev/null)" != "$want" ]; then
  log "installing PyPI requirements into .venv"
  .venv/bin/pip install -q --disable-pip-version-check -c setup/constraints.txt -r setup/requirements.txt
  echo "$want" > $stamp
fi
.venv/bin/python3 -c 'import numpy, cv2, shapely, sklearn, fcl, rospy
assert numpy.__file__.startswith("/usr/"), "Debian NumPy was replaced: " + numpy.__file__
assert shapely.__version__.startswith("2."), shapely.__version__' \
  || { echo "[setup] the virtual environment is broken (see above)" >&2; exit 1; }

# 3. catkin build with the venv's (Debian's) Python. devel/lib/python3/dist-packages
# must exist before the first configure, or setup_cached.sh freezes an empty PYTHONPATH.
PY="$WS/.venv/bin/python3"
mkdir -p build devel/lib/python3/dist-packages
touch build/CATKIN_IGNORE devel/CATKIN_IGNORE
log "building the catkin workspace"
# Python3_EXECUTABLE too: Debian's rosbag_storage pulls in pluginlib's ament_cmake, whose FindPython3 would
# otherwise take the first python3 on PATH (pyenv's, without ament_package).
catkin_make --source "$WS" -DPYTHON_EXECUTABLE="$PY" -DPython3_EXECUTABLE="$PY" "-DNOSETESTS=$PY -m nose" \
  -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=ON -j"$(nproc)" > build/catkin_make.log 2>&1 \
  || { tail -60 build/catkin_make.log >&2; echo "[setup] catkin_make failed, full log: build/catkin_make.log" >&2; exit 1; }
log "ready: source $WS/env.sh"
