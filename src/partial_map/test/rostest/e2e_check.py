#!/usr/bin/env python3
"""End-to-end rostest checker: waits for the navigator's final /exploration/status and checks the
run (termination, explored %, layout calls, result files and their goal counts). Optionally kills
map_analyzer once it has answered `~kill_analyzer_after_calls` layout calls, and then expects
fallbacks."""
import csv
import json
import os
import time
import unittest

import rosnode
import rospy
import rostest
from explore_msgs.msg import ExplorationStatus


class EndToEnd(unittest.TestCase):
    def test_run_to_termination(self):
        rospy.init_node("e2e_check")
        min_pct = rospy.get_param("~min_explored_pct", 95.0)
        terminations = rospy.get_param("~terminations", "no_frontiers,early_stop").split(",")
        kill_after = rospy.get_param("~kill_analyzer_after_calls", 0)
        results_dir = rospy.get_param("~results_dir")
        min_layout_calls = rospy.get_param("~min_layout_calls", 0)
        timeout = rospy.get_param("~timeout", 170.0)
        statuses = []
        rospy.Subscriber("/exploration/status", ExplorationStatus, statuses.append)
        killed_at = None
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not (statuses and statuses[-1].termination):
            if kill_after and killed_at is None and statuses and statuses[-1].layout_calls >= kill_after:
                killed_at = statuses[-1].layout_calls
                rospy.loginfo("e2e_check: killing /map_analyzer after %d layout calls", killed_at)
                rosnode.kill_nodes(["/map_analyzer"])
            time.sleep(0.2)
        self.assertTrue(statuses and statuses[-1].termination, "no final status within %.0f s" % timeout)
        final = statuses[-1]
        rospy.loginfo("e2e_check: %s, %.1f %% explored, %.1f m, %d/%d goals failed, %d layout calls, %d fallbacks",
                      final.termination, final.explored_pct, final.distance_m, final.goals_failed,
                      final.goals_selected, final.layout_calls, final.fallbacks)
        self.assertIn(final.termination, terminations)
        self.assertGreaterEqual(final.explored_pct, min_pct)
        self.assertGreaterEqual(final.layout_calls, min_layout_calls)
        if kill_after:
            self.assertIsNotNone(killed_at, "map_analyzer was never killed")
            self.assertGreater(final.fallbacks, 0, "no fallback recorded after map_analyzer died")
        time.sleep(1.0)
        with open(os.path.join(results_dir, "summary.json")) as f:
            summary = json.load(f)
        self.assertEqual(summary["termination"], final.termination)
        self.assertGreaterEqual(summary["explored_pct"], min_pct)
        self.assertTrue(os.path.isfile(os.path.join(results_dir, "timeseries.csv")))
        self.check_goal_counts(summary, results_dir)
        self.check_layout_early_stop_first(summary)
        self.check_frontiers_dropped(summary)
        self.check_map_alignment(summary)

    def check_map_alignment(self, summary):
        """map_alignment: the simulator's measurement of the final map (grid_slam on a noisy laser, so most
        but not all walls within one cell)."""
        a = summary["map_alignment"]
        self.assertIsNotNone(a, "no map_alignment from /simulator/map_alignment")
        self.assertGreater(a["occupied_cells"], 100)
        self.assertGreater(a["within_1_cell"], 0.8)
        self.assertGreaterEqual(a["within_2_cells"], a["within_1_cell"])

    def check_frontiers_dropped(self, summary):
        """frontiers_dropped: the frontier rules' drops by reason (an object, possibly empty)."""
        dropped = summary["frontiers_dropped"]
        self.assertIsInstance(dropped, dict)
        for reason, count in dropped.items():
            self.assertIn(reason, ("too_small", "unreachable", "little_unknown"))
            self.assertIsInstance(count, int)
            self.assertGreater(count, 0)

    def check_goal_counts(self, summary, results_dir):
        """goals_succeeded / goals_preempted are goals.csv's outcomes; every selected goal has one."""
        with open(os.path.join(results_dir, "goals.csv")) as f:
            outcomes = [g["outcome"] for g in csv.DictReader(f)]
        self.assertEqual(summary["goals_succeeded"], outcomes.count("succeeded"))
        self.assertEqual(summary["goals_preempted"], outcomes.count("preempted"))
        self.assertEqual(summary["goals_failed"], outcomes.count("failed"))
        self.assertEqual(summary["goals_selected"], len(outcomes))

    def check_layout_early_stop_first(self, summary):
        """An early stop is the first request at which the layout's rule held (§4.4); without a
        layout call the rule never held."""
        first = summary["layout_early_stop_first"]
        if summary["layout_calls"] == 0:
            self.assertIsNone(first)
        if summary["termination"] == "early_stop":
            self.assertIsNotNone(first)
            self.assertAlmostEqual(first["sim_time_s"], summary["sim_time_s"], delta=2.0)
            self.assertAlmostEqual(first["explored_pct"], summary["explored_pct"], delta=2.0)
        if first is not None:
            self.assertLessEqual(first["sim_time_s"], summary["sim_time_s"] + 1e-6)
            self.assertLessEqual(first["distance_m"], summary["distance_m"] + 1e-6)


if __name__ == "__main__":
    rostest.rosrun("partial_map", "e2e_check", EndToEnd)
