#!/usr/bin/env bash
# Main job: layout_es (thesis *with L* + early stop) on the bundled `default` world, headless, to
# termination; prints a one-screen summary and writes the explored-area plots (vs time, vs
# distance) next to summary.json / timeseries.csv in the results folder.
#   bash scripts/explore_demo.sh [RESULTS_DIR] [extra explore.launch args, e.g. strategy:=nbv]
set -eo pipefail
WS="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$WS/results/explore_demo}"
shift || true
WALL_LIMIT="${EXPLORE_DEMO_WALL_LIMIT:-570}"   # s; the main job must end within 10 min

if [ ! -f "$WS/devel/setup.bash" ]; then bash "$WS/setup/install.sh"; fi
# shellcheck disable=SC1091
source "$WS/env.sh"
rm -rf "$OUT"
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"

# A private master on a free port, so the demo runs beside tests and other runs.
PORT=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://localhost:$PORT" ROS_HOSTNAME=localhost ROS_HOME="$OUT/ros_home"
echo "explore_demo: layout_es on worlds/default, results in $OUT (log: $OUT/launch.log)"
set -m
start=$(date +%s)
roslaunch -p "$PORT" "$WS/launch/explore.launch" world:=default strategy:=layout_es sync:=true \
  real_time_factor:="${EXPLORE_DEMO_RTF:-50}" results_dir:="$OUT" time_limit:=3600 "$@" >"$OUT/launch.log" 2>&1 </dev/null &
LAUNCH=$!
while kill -0 "$LAUNCH" 2>/dev/null; do
  if [ $(( $(date +%s) - start )) -ge "$WALL_LIMIT" ]; then
    echo "explore_demo: wall-time limit of ${WALL_LIMIT} s reached, stopping the run" >&2
    kill -INT -- "-$LAUNCH" 2>/dev/null || true
    sleep 10
    kill -KILL -- "-$LAUNCH" 2>/dev/null || true
    break
  fi
  sleep 2
done
wait "$LAUNCH" || true
if [ ! -f "$OUT/summary.json" ]; then
  echo "explore_demo: the run produced no summary.json; last lines of $OUT/launch.log:" >&2
  tail -30 "$OUT/launch.log" >&2
  exit 1
fi

python3 - "$OUT" "$(( $(date +%s) - start ))" <<'PY'
import csv, json, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, wall = sys.argv[1], int(sys.argv[2])
s = json.load(open(os.path.join(out, "summary.json")))
rows = list(csv.DictReader(open(os.path.join(out, "timeseries.csv"))))
t = [float(r["sim_time_s"]) for r in rows]
d = [float(r["distance_m"]) for r in rows]
p = [float(r["explored_pct"]) for r in rows]
for x, label, name in ((t, "simulated time [s]", "explored_vs_time.png"),
                       (d, "distance travelled [m]", "explored_vs_distance.png")):
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(x, p, color="tab:blue")
    ax.set_xlabel(label)
    ax.set_ylabel("explored area [% of reachable free area]")
    ax.set_ylim(0, 100)
    ax.grid(True, alpha=0.3)
    ax.set_title("%s on %s (alpha %.2f)" % (s["strategy"], s["world"], s["alpha"]))
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=120)
    plt.close(fig)
fmt = lambda v: "-" if v is None else "%.0f s" % v
print("=" * 60)
print(" exploration summary: %s on %s" % (s["strategy"], s["world"]))
print("=" * 60)
print(" termination         %s" % s["termination"])
print(" simulated time      %.1f s" % s["sim_time_s"])
print(" distance travelled  %.1f m" % s["distance_m"])
print(" explored area       %.1f %%" % s["explored_pct"])
print(" goals               %d selected, %d failed (failure ratio %.3f)" % (
    s["goals_selected"], s["goals_failed"], s["goal_failure_ratio"]))
print(" time to 90/95/99 %%  %s / %s / %s" % tuple(fmt(s["time_to_pct"][k]) for k in ("90", "95", "99")))
lat = s["layout_latency_ms"]
print(" layout calls        %d (p50 %s ms, p95 %s ms, max %s ms), fallbacks %d" % (
    s["layout_calls"], *("-" if lat[k] is None else "%.0f" % lat[k] for k in ("p50", "p95", "max")), s["fallbacks"]))
print(" wall time           %.1f s in the navigator, %d s in total" % (s["wall_time_s"], wall))
print(" files               %s/{summary.json,timeseries.csv,goals.csv,explored_vs_time.png,explored_vs_distance.png}" % out)
print("=" * 60)
PY
