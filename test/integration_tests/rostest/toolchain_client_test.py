#!/usr/bin/env python3
"""Toolchain rostest node: calls the C++ fixture's explore_msgs service under use_sim_time."""
import sys
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import OccupancyGrid
from explore_msgs.srv import GetNextGoal, GetNextGoalRequest, GetNextGoalResponse


def grid(width, height, unknown):
    g = OccupancyGrid()
    g.header.frame_id = "map"
    g.info.width, g.info.height, g.info.resolution = width, height, 0.1
    g.info.origin.position.x, g.info.origin.position.y = -1.0, 2.0
    g.info.origin.orientation.w = 1.0
    g.data = [0] * (width * height)
    for col, row in unknown:
        g.data[row * width + col] = -1
    return g


class ToolchainTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("toolchain_client_test")
        rospy.wait_for_service("toolchain/next_goal", timeout=30.0)
        cls.call = rospy.ServiceProxy("toolchain/next_goal", GetNextGoal)
        # Our own subscription to /clock connects a moment after the service is up: until then
        # rospy's simulated time reads 0.
        deadline = time.monotonic() + 30.0
        while rospy.Time.now().is_zero() and time.monotonic() < deadline:
            time.sleep(0.01)

    def test_interpreter_is_the_venv(self):
        self.assertIn(".venv", sys.executable)
        import numpy
        import shapely
        self.assertTrue(shapely.__version__.startswith("2."))
        self.assertTrue(numpy.__file__.startswith("/usr/"), numpy.__file__)

    def test_sim_time_advances(self):
        t0 = rospy.Time.now().to_sec()
        self.assertGreaterEqual(t0, 1000.0)  # the fixture's clock starts at 1000 s
        rospy.sleep(2.0)  # simulated seconds: 0.1 s of wall time at factor 20
        self.assertGreaterEqual(rospy.Time.now().to_sec() - t0, 2.0)

    def test_goal_is_the_unknown_centroid(self):
        res = self.call(GetNextGoalRequest(map=grid(4, 3, [(1, 0), (3, 2)])))
        self.assertEqual(res.status, GetNextGoalResponse.GOAL)
        self.assertAlmostEqual(res.goal.pose.position.x, -1.0 + 2.5 * 0.1, places=5)
        self.assertAlmostEqual(res.goal.pose.position.y, 2.0 + 1.5 * 0.1, places=5)
        self.assertGreaterEqual(res.goal.header.stamp.to_sec(), 1000.0)

    def test_known_map_has_no_goal(self):
        res = self.call(GetNextGoalRequest(map=grid(3, 3, [])))
        self.assertEqual(res.status, GetNextGoalResponse.NO_FRONTIERS)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "toolchain", ToolchainTest)
