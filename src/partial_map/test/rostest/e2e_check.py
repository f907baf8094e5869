#!/usr/bin/env python3
"""End-to-end rostest checker: waits for the navigator's final /exploration/status and checks the
run (termination, explored %, result files). Optionally kills map_analyzer once it has answered
`~kill_analyzer_after_calls` layout calls, and then expects fallbacks."""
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
        if kill_after:
            self.assertIsNotNone(killed_at, "map_analyzer was never killed")
            self.assertGreater(final.fallbacks, 0, "no fallback recorded after map_analyzer died")
        time.sleep(1.0)
        with open(os.path.join(results_dir, "summary.json")) as f:
            summary = json.load(f)
        self.assertEqual(summary["termination"], final.termination)
        self.assertGreaterEqual(summary["explored_pct"], min_pct)
        self.assertTrue(os.path.isfile(os.path.join(results_dir, "timeseries.csv")))


if __name__ == "__main__":
    rostest.rosrun("partial_map", "e2e_check", EndToEnd)
