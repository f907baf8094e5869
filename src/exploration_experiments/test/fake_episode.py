"""Stand-in for `roslaunch launch/explore.launch ...` in the runner tests (PARTIAL_MAP_EPISODE_COMMAND).

Takes the same name:=value arguments, checks nothing itself but records what it saw
(environment, arguments) in seen.json, binds the master port like a master would, and
then behaves according to the strategy name:
  broken  -> roslaunch-like error line, exit 1 (a launch file that does not load)
  crash   -> a few timeseries rows, a roslaunch-like "process has died" line, exit 1
  hang    -> a timeseries row, a child in its own session (like a roslaunch node), then sleeps
  stopped -> sleeps, and on SIGINT writes a `crashed` summary.json, as the navigator does when stopped
  linger  -> writes its results, then waits for SIGINT like roslaunch with a non-required node
  survive -> a node's "process has died" line (as map_analyzer's), then a row every 0.2 s for 2 s, then
             its results (the stack goes on without that node)
  other   -> writes timeseries.csv and summary.json (values depend on strategy and seed), exits 0
FAKE_EPISODE_SECONDS=S in the environment makes every episode take S seconds between its timeseries
and its summary (an episode that is still running when a test acts), without changing what it writes.
"""
import json
import os
import signal
import socket
import subprocess
import sys
import time


def main():
    args = dict(arg.split(":=", 1) for arg in sys.argv[1:])
    out = args["results_dir"]
    port = int(os.environ["ROS_MASTER_URI"].rsplit(":", 1)[1].strip("/"))
    master = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    master.bind((os.environ["ROS_IP"], port))   # fails loudly if two episodes got the same address and port
    master.listen(1)
    with open(os.path.join(out, "seen.json"), "w") as handle:
        json.dump({"args": args, "pid": os.getpid(), "pgid": os.getpgid(0),
                   "sigint_ignored": signal.getsignal(signal.SIGINT) is signal.SIG_IGN,
                   "env": {k: os.environ.get(k) for k in ("ROS_MASTER_URI", "ROS_IP", "ROS_HOSTNAME",
                                                          "ROS_LOG_DIR", "ROS_HOME")}}, handle)
    strategy, seed = args["strategy"], int(args["seed"])
    if strategy == "broken":
        print("\x1b[31mRLException: while processing explore.launch: no such file\x1b[0m", flush=True)
        sys.exit(1)
    speed = {"nbv": 1.0, "layout": 1.15, "layout_es": 1.3}.get(strategy, 1.0) + 0.01 * seed
    rows = []
    for step in range(11):
        t = 10.0 * step / speed
        rows.append((t, 1.5 * t * speed * 0.9, min(100.0, 10.0 * step), step, step // 4))
    with open(os.path.join(out, "timeseries.csv"), "w") as handle:
        handle.write("sim_time_s,distance_m,explored_pct,goals_selected,goals_failed\n")
        count = 3 if strategy in ("crash", "hang") else len(rows)
        for row in rows[:count]:
            handle.write(",".join("%g" % v for v in row) + "\n")
    time.sleep(float(os.environ.get("FAKE_EPISODE_SECONDS", "0")))
    if strategy == "crash":
        print("[navigator-5] process has died [pid 42, exit code 1, cmd navigator]", flush=True)
        sys.exit(1)
    if strategy == "stopped":
        def write_crashed(*_):
            with open(os.path.join(out, "summary.json"), "w") as handle:
                json.dump({"world": args["world"], "strategy": strategy, "seed": seed, "termination": "crashed",
                           "sim_time_s": 5.0}, handle)
            sys.exit(0)
        signal.signal(signal.SIGINT, write_crashed)
        time.sleep(1000)
    if strategy == "survive":
        print("[map_analyzer-5] process has died [pid 43, exit code -9, cmd layout_service]", flush=True)
        for step in range(10):
            time.sleep(0.2)
            with open(os.path.join(out, "timeseries.csv"), "a") as handle:
                handle.write("%g,0,30,3,0\n" % (30.0 + step))
    if strategy == "hang":
        child = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(1000)"], start_new_session=True)
        with open(os.path.join(out, "child.pid"), "w") as handle:
            handle.write(str(child.pid))
        time.sleep(1000)
    last = rows[-1]
    summary = {"world": args["world"], "strategy": strategy, "alpha": float(args["alpha"]), "seed": seed,
               "termination": "early_stop" if strategy == "layout_es" else "no_frontiers",
               "sim_time_s": last[0], "distance_m": last[1], "explored_pct": last[2],
               "goals_selected": last[3], "goals_failed": last[4], "goal_failure_ratio": last[4] / last[3],
               "time_to_pct": {"90": rows[9][0], "95": rows[10][0], "99": rows[10][0]},
               "layout_calls": 0 if strategy == "nbv" else 10,
               "layout_latency_ms": {"p50": 20.0, "p95": 40.0, "max": 50.0}, "fallbacks": 0,
               "wall_time_s": 0.1}
    tmp = os.path.join(out, ".summary.tmp")
    with open(tmp, "w") as handle:
        json.dump(summary, handle)
    os.replace(tmp, os.path.join(out, "summary.json"))
    if strategy == "linger":
        signal.signal(signal.SIGINT, lambda *_: sys.exit(0))
        time.sleep(1000)


if __name__ == "__main__":
    main()
