#!/usr/bin/env python3
"""Whole-stack real-time factor: runs launch/explore.launch headless in sync mode (lockstep, doc/interfaces.md:
the clock waits for grid_slam, the planner and the navigator at every step) with the simulator capped at
--real-time-factor (0 = as fast as the slowest node allows), for each strategy on a world (default: the
largest bundled one), and prints the achieved real-time factor (simulated s per wall s), where the wall
time went (simulating vs paused in goal requests, split into layout service and exploration from the
exploration node's log lines), the CPU time per node (simulator, grid_slam, planner, exploration,
map_analyzer, navigator; read from /proc while it runs) in total and per simulated second, and the
scans grid_slam never got (its own count of gaps in the /scan sequence, and in lockstep the scans
announced by the simulator that did not arrive, summary.json "lockstep").

  source env.sh && rosrun exploration_experiments benchmark_stack.py [--world NAME] [--strategies layout_es,nbv]
      [--time-limit SIM_S] [--real-time-factor CAP] [--sync true|false] [--out DIR] [--json FILE]
  (or `python3 scripts/benchmark_stack.py ...` at the repository root: a link to this file)
"""
import argparse
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time

from exploration_experiments.episodes.world_resolution import repository_root

WS = repository_root()
NODES = ("simulator", "grid_slam", "move_base", "exploration", "map_analyzer", "navigator")
CLK = os.sysconf("SC_CLK_TCK")


def largest_world():
    best, area = None, -1.0
    root = os.path.join(WS, "worlds")
    for name in sorted(os.listdir(root)):
        rooms = os.path.join(root, name, name + "_rooms.json")
        if os.path.isfile(rooms):
            a = sum(r["area_m2"] for r in json.load(open(rooms))["rooms"])
            if a > area:
                best, area = name, a
    return best


def node_cpu_seconds(token):
    """CPU seconds (user + system, with reaped children) per ROS node name, from /proc, counting only
    the processes of this run (they inherit BENCHMARK_TOKEN; other runs on the machine do not)."""
    out = {}
    marker = ("BENCHMARK_TOKEN=" + token).encode()
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            cmd = open("/proc/%s/cmdline" % pid, "rb").read().split(b"\0")
            if marker not in open("/proc/%s/environ" % pid, "rb").read().split(b"\0"):
                continue
            stat = open("/proc/%s/stat" % pid).read()
        except OSError:
            continue
        name = next((a[len(b"__name:="):].decode() for a in cmd if a.startswith(b"__name:=")), None)
        if name not in NODES:
            continue
        fields = stat[stat.rindex(")") + 2:].split()
        out[name] = sum(int(v) for v in fields[11:15]) / CLK  # utime stime cutime cstime
    return out


REQUEST_LOG = re.compile(r"exploration \[[\w]+\]: .*?, (\d+) ms(?: \(layout (\d+) ms\))?")


def paused_wall_seconds(log_path):
    """Wall seconds spent inside goal requests (sync mode pauses the simulator meanwhile), from the
    exploration node's per-request log lines: (requests, total, of which in the layout service)."""
    n, total, layout = 0, 0.0, 0.0
    with open(log_path, errors="replace") as f:
        for line in f:
            m = REQUEST_LOG.search(line)
            if m:
                n += 1
                total += int(m.group(1)) / 1e3
                layout += int(m.group(2) or 0) / 1e3
    return n, total, layout


SLAM_LOG = re.compile(r"\[[\d.]+, ([\d.]+)\]: grid_slam: (\d+) scans received, (\d+) dropped before reaching the node, "
                      r"(\d+) processed")


def slam_scan_counts(log_path):
    """grid_slam's newest "N scans received, M dropped ..." line (logged once a simulated minute, the
    simulated time in its prefix): (sim_time_s, received, lost in the /scan sequence, processed), or None.
    The simulated time counts from the simulator's start, before the navigator's run begins."""
    last = None
    with open(log_path, errors="replace") as f:
        for line in f:
            m = SLAM_LOG.search(line)
            if m:
                last = (float(m.group(1)),) + tuple(int(v) for v in m.groups()[1:])
    return last


def run(world, strategy, time_limit, rtf_cap, out, sync=True):
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    token = "%d-%d" % (os.getpid(), port)
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port, ROS_HOSTNAME="localhost", BENCHMARK_TOKEN=token,
               ROS_HOME=os.path.join(out, "ros_home"))
    cmd = ["roslaunch", "-p", str(port), os.path.join(WS, "launch", "explore.launch"), "world:=" + world,
           "strategy:=" + strategy, "sync:=" + ("true" if sync else "false"), "real_time_factor:=%g" % rtf_cap,
           "results_dir:=" + out,
           "time_limit:=%g" % time_limit]
    cpu = {}
    t0 = time.monotonic()
    with open(os.path.join(out, "launch.log"), "w") as log:
        p = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                             start_new_session=True)
        try:
            while p.poll() is None:
                for k, v in node_cpu_seconds(token).items():
                    cpu[k] = max(cpu.get(k, 0.0), v)  # keep the last reading before a node exits
                time.sleep(0.5)
        except KeyboardInterrupt:
            os.killpg(p.pid, signal.SIGINT)
            p.wait()
            raise
    wall = time.monotonic() - t0
    summary_path = os.path.join(out, "summary.json")
    if not os.path.isfile(summary_path):
        sys.exit("benchmark: %s produced no summary.json, see %s/launch.log" % (strategy, out))
    return json.load(open(summary_path)), cpu, wall


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--world", default=None, help="bundled world name (default: the largest)")
    ap.add_argument("--strategies", default="layout_es,nbv")
    ap.add_argument("--time-limit", type=float, default=900.0, help="simulated seconds per run")
    ap.add_argument("--real-time-factor", type=float, default=50.0,
                    help="simulator cap; 0 = as fast as possible (in sync mode: as fast as the slowest node allows)")
    ap.add_argument("--sync", default="true", choices=("true", "false"),
                    help="explore.launch sync: true = lockstep (the default of experiments), false = free-running")
    ap.add_argument("--out", default=os.path.join(WS, "results", "benchmark"))
    ap.add_argument("--json", default=None, help="also write the figures of every run to this file")
    a = ap.parse_args()
    if a.real_time_factor < 0:
        ap.error("--real-time-factor must be >= 0")
    world = a.world or largest_world()
    load = os.getloadavg()[0]
    print("benchmark: load average %.1f at the start (other jobs on the machine slow the stack down)" % load)
    print("benchmark: world %s, %d cores, %s, simulator %s" % (
        world, os.cpu_count(), "sync mode (lockstep)" if a.sync == "true" else "free-running (sync:=false)",
        "as fast as possible" if a.real_time_factor == 0 else "capped at %gx" % a.real_time_factor))
    figures = []
    for strategy in a.strategies.split(","):
        load_start = os.getloadavg()[0]
        s, cpu, wall = run(world, strategy, a.time_limit, a.real_time_factor, os.path.join(a.out, strategy),
                           sync=a.sync == "true")
        rtf = s["sim_time_s"] / s["wall_time_s"] if s["wall_time_s"] > 0 else float("nan")
        print("\n%s: %s after %.0f simulated s, %.1f %% explored" % (strategy, s["termination"], s["sim_time_s"],
                                                                     s["explored_pct"]))
        print("  load average %.1f at the end" % os.getloadavg()[0])
        print("  real-time factor %.1fx (%.0f sim s / %.1f wall s in the navigator; %.1f s with start-up)"
              % (rtf, s["sim_time_s"], s["wall_time_s"], wall))
        n, paused, layout = paused_wall_seconds(os.path.join(a.out, strategy, "launch.log"))
        running = s["wall_time_s"] - paused
        print("  wall time: %.1f s simulating (%.1fx while the clock ran), %.1f s in %d goal requests "
              "(clock paused): %.1f s layout service, %.1f s exploration itself"
              % (running, s["sim_time_s"] / running if running > 0 else float("nan"), paused, n, layout,
                 paused - layout))
        total = sum(cpu.values()) or 1.0
        sim_s = s["sim_time_s"] or float("nan")
        print("  CPU time per node (of %.1f s; CPU s per simulated s):" % total)
        for name in NODES:
            if name in cpu:
                print("    %-13s %7.1f s  %5.1f %%  %.4f" % (name, cpu[name], 100.0 * cpu[name] / total, cpu[name] / sim_s))
        print("    %-13s %7.1f s          %.4f" % ("all", total, total / sim_s))
        lat = s["layout_latency_ms"]
        if s["layout_calls"]:
            print("  layout service: %d calls, p50 %.0f ms, p95 %.0f ms, max %.0f ms"
                  % (s["layout_calls"], lat["p50"], lat["p95"], lat["max"]))
        counts = slam_scan_counts(os.path.join(a.out, strategy, "launch.log"))
        lock = s.get("lockstep")
        if counts:
            print("  grid_slam at %.0f simulated s (its last minutely log line): %d scans received, %d lost in the /scan "
                  "sequence, %d processed" % counts)
        if lock:
            print("  lockstep: %d scans announced but never received by grid_slam, %d watchdog expiries"
                  % (lock["scans_dropped"], lock["watchdog_timeouts"]))
        figures.append({
            "strategy": strategy, "world": world, "sync": a.sync == "true", "real_time_factor_cap": a.real_time_factor,
            "termination": s["termination"], "sim_time_s": s["sim_time_s"], "explored_pct": s["explored_pct"],
            "wall_time_s": s["wall_time_s"], "wall_with_startup_s": wall, "achieved_factor": rtf,
            "load_average_start": load_start, "load_average_end": os.getloadavg()[0],
            "cpu_s": cpu, "cpu_s_per_sim_s": {k: v / sim_s for k, v in cpu.items()},
            "slam_scans": dict(zip(("at_sim_time_s", "received", "lost_in_sequence", "processed"), counts))
            if counts else None,
            "lockstep": lock, "goals_selected": s["goals_selected"], "layout_calls": s["layout_calls"]})
    if a.json:
        with open(a.json, "w") as f:
            json.dump(figures, f, indent=1)


if __name__ == "__main__":
    main()
