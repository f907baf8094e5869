#!/usr/bin/env python3
"""rostest: the navigator's goal loop against fakes. The first goal lies in a wall (the fake
move_base aborts it), the second is reached, then exploration reports NO_FRONTIERS."""
import csv
import json
import os
import shutil
import sys
import threading
import time
import unittest

import rospy
import rostest
from explore_msgs.srv import GetNextGoalResponse
from std_srvs.srv import EmptyResponse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import navigator_fakes  # noqa: E402

RESULTS = "/tmp/partial_map_navigator_test/results"
WALL_GOAL = (3.0, 0.05)
FREE_GOAL = (1.5, 1.5)
SPEC_KEYS = {"world", "strategy", "alpha", "seed", "termination", "sim_time_s", "distance_m", "explored_pct",
             "goals_selected", "goals_failed", "goal_failure_ratio", "time_to_pct", "layout_calls",
             "layout_latency_ms", "fallbacks", "wall_time_s"}
# Documented extensions (package README); the SPEC keys keep their names and meaning.
EXTENSION_KEYS = {"goals_repeated", "goals_preempted", "goals_succeeded", "next_goal_failures", "layout_early_stop_first",
                  "lockstep", "localization", "map_alignment", "frontiers_dropped", "fallbacks_by_reason",
                  "return_to_start"}


class NavigatorTest(unittest.TestCase):
    def setUp(self):
        self.requests = []
        self.pauses = self.resumes = 0
        self.statuses = []
        self.lock = threading.Lock()

    def on_next_goal(self, req):
        with self.lock:
            self.requests.append(req)
            n = len(self.requests)
        res = GetNextGoalResponse()
        res.goal.header.frame_id = "map"
        res.goal.pose.orientation.w = 1.0
        res.layout_latency_s = 0.05
        res.fallback = n == 2
        if res.fallback:
            res.fallback_reason = "layout service failed: no answer from /map_analyzer/predict_layout within 5 s"
        res.layout_early_stop = n >= 2  # the first time it holds is recorded, not the later ones
        if n == 1:
            res.status = GetNextGoalResponse.GOAL
            res.goal.pose.position.x, res.goal.pose.position.y = WALL_GOAL
        elif n == 2:
            res.status = GetNextGoalResponse.GOAL
            res.goal.pose.position.x, res.goal.pose.position.y = FREE_GOAL
        else:
            res.status = GetNextGoalResponse.NO_FRONTIERS
        return res

    def on_move_base(self, goal):
        time.sleep(0.3)
        p = goal.target_pose.pose.position
        if abs(p.x - WALL_GOAL[0]) < 0.01 and abs(p.y - WALL_GOAL[1]) < 0.01:
            self.move_base.set_aborted(text="goal is inside an obstacle")
        else:
            self.move_base.set_succeeded()

    def on_pause(self, _):
        self.pauses += 1
        return EmptyResponse()

    def on_resume(self, _):
        self.resumes += 1
        return EmptyResponse()

    def test_goal_loop(self):
        shutil.rmtree(os.path.dirname(RESULTS), ignore_errors=True)
        rospy.init_node("navigator_node_check")
        navigator_fakes.serve_fakes(self)
        final = navigator_fakes.wait_until_finished(self.statuses)
        self.assertIsNotNone(final, "the navigator did not finish")
        self.assertEqual(final.termination, "no_frontiers")
        self.assertEqual(final.state, "finished")
        self.assertEqual(final.goals_selected, 2)
        self.assertEqual(final.goals_failed, 1)
        self.assertEqual(final.fallbacks, 1)
        self.assertEqual(final.layout_calls, 3)
        self.assertAlmostEqual(final.explored_pct, 50.0, places=3)
        # The failed goal is sent back as blacklisted with every later request.
        self.assertEqual(len(self.requests), 3)
        self.assertEqual(len(self.requests[0].blacklist), 0)
        for req in self.requests[1:]:
            self.assertEqual(len(req.blacklist), 1)
            self.assertAlmostEqual(req.blacklist[0].x, WALL_GOAL[0], places=3)
        self.assertEqual(self.requests[0].robot_pose.header.frame_id, "map")
        self.assertAlmostEqual(self.requests[0].robot_pose.pose.position.x, 1.0, places=3)
        self.assertEqual(self.requests[0].strategy, "nbv")
        # sync: simulated time was paused for every request and resumed after.
        self.assertEqual(self.pauses, 3)
        self.assertGreaterEqual(self.resumes, 3)

        time.sleep(0.5)
        with open(os.path.join(RESULTS, "summary.json")) as f:
            summary = json.load(f)
        self.assertEqual(set(summary), SPEC_KEYS | EXTENSION_KEYS)
        # No ground-truth pose topic and no wall in the fake map: nothing to measure.
        self.assertIsNone(summary["localization"])
        self.assertIsNone(summary["map_alignment"])
        self.assertIsNone(summary["lockstep"])  # sync pauses without lockstep (fake simulator)
        self.assertEqual(summary["goals_repeated"], 0)
        self.assertEqual(summary["termination"], "no_frontiers")
        self.assertEqual(summary["fallbacks"], 1)
        self.assertEqual(summary["fallbacks_by_reason"], {"layout_timeout": 1})
        self.assertEqual(summary["world"], "fake")
        self.assertEqual(summary["seed"], 7)
        self.assertAlmostEqual(summary["goal_failure_ratio"], 0.5)
        self.assertEqual(set(summary["time_to_pct"]), {"90", "95", "99"})
        self.assertIsNone(summary["time_to_pct"]["90"])
        self.assertAlmostEqual(summary["layout_latency_ms"]["max"], 50.0, places=3)
        with open(os.path.join(RESULTS, "timeseries.csv")) as f:
            rows = list(csv.reader(f))
        self.assertEqual(rows[0], ["sim_time_s", "distance_m", "explored_pct", "goals_selected", "goals_failed"])
        self.assertGreaterEqual(len(rows), 2)
        self.assertEqual(rows[-1][3:], ["2", "1"])
        with open(os.path.join(RESULTS, "goals.csv")) as f:
            goals = list(csv.DictReader(f))
        self.assertEqual([g["outcome"] for g in goals], ["failed", "succeeded"])
        self.assertTrue(goals[0]["reason"].startswith("ABORTED"), goals[0]["reason"])
        self.assertEqual(goals[1]["reason"], "")
        self.assertEqual(summary["goals_succeeded"], 1)
        self.assertEqual(summary["goals_preempted"], 0)
        # The second request (after the failure, before the 0.3 s drive to the free goal ends).
        first = summary["layout_early_stop_first"]
        self.assertEqual(set(first), {"sim_time_s", "distance_m", "explored_pct"})
        self.assertGreaterEqual(first["sim_time_s"], float(goals[0]["sim_time_s"]) - 0.01)
        self.assertLess(first["sim_time_s"], float(goals[1]["sim_time_s"]) - 0.1)
        self.assertAlmostEqual(first["explored_pct"], 50.0, places=3)
        self.assertGreaterEqual(first["distance_m"], 0.0)


if __name__ == "__main__":
    rostest.rosrun("partial_map", "navigator_node", NavigatorTest)
