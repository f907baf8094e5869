#!/usr/bin/env python3
"""rostest e2e_controls.test: pause on explore/resume (no goal sent from one simulated second after
the pause until the resume, then goals again), the frontiers on explore/frontiers, and
~return_to_start (the run ends with the robot within 0.5 m of its start, ground truth)."""
import json
import math
import os
import threading
import time
import unittest

import rospy
import rostest
from explore_msgs.msg import ExplorationStatus
from explore_msgs.srv import GetGroundTruth
from move_base_msgs.msg import MoveBaseActionGoal
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool
from visualization_msgs.msg import MarkerArray

PAUSE_S = 15.0  # simulated seconds paused


class Controls(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.goals = []      # simulated receive times of move_base goals
        self.statuses = []
        self.truth = None
        self.frontier_markers = []

    def on_goal(self, _msg):
        with self.lock:
            self.goals.append(rospy.get_time())

    def on_truth(self, msg):
        self.truth = msg.pose.pose.position

    def wait_sim(self, seconds, wall_timeout=120.0):
        end = rospy.get_time() + seconds
        deadline = time.monotonic() + wall_timeout
        while rospy.get_time() < end and time.monotonic() < deadline:
            time.sleep(0.05)

    def wait_for(self, predicate, wall_timeout):
        deadline = time.monotonic() + wall_timeout
        while not predicate() and time.monotonic() < deadline:
            time.sleep(0.1)
        return predicate()

    def test_pause_resume_and_return_to_start(self):
        rospy.init_node("e2e_controls_check")
        results_dir = rospy.get_param("~results_dir")
        rospy.Subscriber("/move_base/goal", MoveBaseActionGoal, self.on_goal)
        rospy.Subscriber("/exploration/status", ExplorationStatus, self.statuses.append)
        rospy.Subscriber("/base_pose_ground_truth", Odometry, self.on_truth)
        rospy.Subscriber("/explore/frontiers", MarkerArray, self.frontier_markers.append)
        resume = rospy.Publisher("/explore/resume", Bool, queue_size=1, latch=True)
        rospy.wait_for_service("/simulator/ground_truth", timeout=60)
        start = rospy.ServiceProxy("/simulator/ground_truth", GetGroundTruth)().start_pose.position

        self.assertTrue(self.wait_for(lambda: len(self.goals) >= 2, 90), "the exploration sent no goals")
        resume.publish(Bool(data=False))
        paused_at = rospy.get_time()
        self.wait_sim(PAUSE_S)
        with self.lock:
            late = [t for t in self.goals if t > paused_at + 1.0]
        self.assertEqual(late, [], "goals sent %.1f s or more after the pause" % 1.0)
        self.assertTrue(any(s.state == "paused" for s in self.statuses), "no paused status")
        resume.publish(Bool(data=True))
        resumed_at = rospy.get_time()
        self.assertTrue(self.wait_for(lambda: any(t > resumed_at for t in self.goals), 60), "no goal after the resume")

        self.assertTrue(self.wait_for(lambda: self.statuses and self.statuses[-1].termination, 200),
                        "no final status")
        final = self.statuses[-1]
        self.assertIn(final.termination, ("no_frontiers", "early_stop"))
        self.assertGreaterEqual(final.explored_pct, 95.0)
        self.assertTrue(any(s.state == "returning" for s in self.statuses), "it did not drive back")
        self.assertIsNotNone(self.truth)
        gap = math.hypot(self.truth.x - start.x, self.truth.y - start.y)
        self.assertLess(gap, 0.5, "ended %.2f m from the start" % gap)
        self.assertTrue(self.frontier_markers, "nothing on explore/frontiers")
        time.sleep(1.0)
        with open(os.path.join(results_dir, "summary.json")) as f:
            summary = json.load(f)
        self.assertTrue(summary["return_to_start"]["reached"])
        self.assertLess(summary["return_to_start"]["distance_m"], 0.5)
        self.assertGreaterEqual(summary["return_to_start"]["sim_time_s"], summary["sim_time_s"])


if __name__ == "__main__":
    rostest.rosrun("partial_map", "e2e_controls_check", Controls)
