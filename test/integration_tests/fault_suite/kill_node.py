#!/usr/bin/env python3
"""Fault injector, run inside an episode's ROS graph (ROS_MASTER_URI of the episode):

    kill_node.py NODE AT_SIM_S [--state STATE] [--timeout WALL_S]

waits until /clock reaches AT_SIM_S simulated seconds (and, with --state, until the latest
/exploration/status is in that state, e.g. `exploring`: a goal is out), asks the node's own XML-RPC
API for its PID and sends it SIGKILL: no shutdown hook runs, as when a node segfaults or the OOM
killer takes it. Prints one JSON line: node, pid, sim_time_s (the /clock it acted on), wall_time
(time.time()), state. Exits 1 with a JSON `error` when it could not (no /clock, node not found).
"""
import argparse
import json
import os
import signal
import sys
import threading
import time
import xmlrpc.client

import rosgraph
import rospy
from explore_msgs.msg import ExplorationStatus
from rosgraph_msgs.msg import Clock

CALLER = "/fault_injector"


def node_pid(name):
    master = rosgraph.Master(CALLER)
    uri = master.lookupNode(name)
    code, _, pid = xmlrpc.client.ServerProxy(uri).getPid(CALLER)
    if code != 1:
        raise RuntimeError("getPid of %s answered %s" % (name, code))
    return int(pid)


def main(argv=None):
    parser = argparse.ArgumentParser()
    parser.add_argument("node")
    parser.add_argument("at_sim_s", type=float)
    parser.add_argument("--state", default=None)
    parser.add_argument("--timeout", type=float, default=120.0)
    args = parser.parse_args(argv)
    name = args.node if args.node.startswith("/") else "/" + args.node
    lock = threading.Lock()
    seen = {"clock": None, "state": None}

    def on_clock(msg):
        with lock:
            seen["clock"] = msg.clock.to_sec()

    def on_status(msg):
        with lock:
            seen["state"] = msg.state

    rospy.init_node("fault_injector", anonymous=False, disable_signals=True)
    rospy.Subscriber("/clock", Clock, on_clock, queue_size=1)
    rospy.Subscriber("/exploration/status", ExplorationStatus, on_status, queue_size=10)
    deadline = time.monotonic() + args.timeout
    while time.monotonic() < deadline:
        with lock:
            clock, state = seen["clock"], seen["state"]
        if clock is not None and clock >= args.at_sim_s and (args.state is None or state == args.state):
            break
        time.sleep(0.005)
    else:
        print(json.dumps({"error": "/clock %s, state %s: the moment to kill %s never came within %.0f s"
                          % (seen["clock"], seen["state"], name, args.timeout)}), flush=True)
        return 1
    try:
        pid = node_pid(name)
        os.kill(pid, signal.SIGKILL)
    except Exception as error:  # a node that is not there is the test's failure, with its reason
        print(json.dumps({"error": "cannot kill %s: %s" % (name, error)}), flush=True)
        return 1
    print(json.dumps({"node": name, "pid": pid, "sim_time_s": clock, "wall_time": time.time(), "state": state}),
          flush=True)
    return 0


if __name__ == "__main__":
    code = main()
    rospy.signal_shutdown("done")
    sys.exit(code)
