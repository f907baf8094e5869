#!/usr/bin/env python3
"""rostest: what the navigator asks for while it drives (navigator_frontier_check.test).

The fake move_base holds every goal until it is preempted. The fake exploration node answers:
- ~precompute false (sync mode's default): goal A; frontier checks that still contain A's frontier,
  then one that does not -> the navigator preempts A and, the clock still paused, makes a full goal
  request (goal B); later checks say NO_FRONTIERS -> B is preempted and the full request that follows
  says NO_FRONTIERS -> the run ends.
- ~precompute true (the thesis's §5.3 asynchronous request): every request is a full goal request;
  the second names B with A's frontier gone -> the navigator switches to B; then NO_FRONTIERS.
"""
import csv
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
from explore_msgs.msg import Frontier
from explore_msgs.srv import GetNextGoalResponse
from geometry_msgs.msg import Point
from std_srvs.srv import EmptyResponse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import navigator_fakes  # noqa: E402

GOAL_A = (1.5, 1.5)
GOAL_B = (0.5, 1.8)
CHECKS_WITH_A = 2  # frontier checks that still see A's frontier before it disappears


def frontier_at(fid, xy):
    return Frontier(id=fid, cells=[Point(x=xy[0], y=xy[1])], candidate=Point(x=xy[0], y=xy[1]))


class NavigatorFrontierCheckTest(unittest.TestCase):
    def setUp(self):
        self.requests = []
        self.paused_at_request = []
        self.paused = False
        self.pauses = 0
        self.statuses = []
        self.sent = []
        self.lock = threading.Lock()

    def answer(self, req, n):
        res = GetNextGoalResponse()
        res.goal.header.frame_id = "map"
        res.goal.pose.orientation.w = 1.0
        res.layout_latency_s = -1.0 if req.frontiers_only else 0.05
        checks = sum(r.frontiers_only for r in self.requests)
        if req.frontiers_only:
            if checks <= CHECKS_WITH_A:
                res.status = GetNextGoalResponse.GOAL
                res.frontiers = [frontier_at(0, GOAL_A), frontier_at(1, GOAL_B)]
            elif checks == CHECKS_WITH_A + 1:
                res.status = GetNextGoalResponse.GOAL
                res.frontiers = [frontier_at(1, GOAL_B)]
            else:
                res.status = GetNextGoalResponse.NO_FRONTIERS
            return res
        full = n - checks
        if full == 1:
            res.status = GetNextGoalResponse.GOAL
            res.goal.pose.position.x, res.goal.pose.position.y = GOAL_A
            res.frontiers = [frontier_at(0, GOAL_A), frontier_at(1, GOAL_B)]
        elif full == 2 and (self.precompute or checks == CHECKS_WITH_A + 1):
            res.status = GetNextGoalResponse.GOAL
            res.goal.pose.position.x, res.goal.pose.position.y = GOAL_B
            res.frontiers = [frontier_at(1, GOAL_B)]
        else:
            res.status = GetNextGoalResponse.NO_FRONTIERS
        return res

    def on_next_goal(self, req):
        with self.lock:
            # doc/thesis_choices.md item 7: every request, a check included, runs with the clock paused.
            self.paused_at_request.append(self.paused)
            self.requests.append(req)
            return self.answer(req, len(self.requests))

    def on_move_base(self, goal):
        p = goal.target_pose.pose.position
        self.sent.append((round(p.x, 2), round(p.y, 2)))
        while not rospy.is_shutdown() and not self.move_base.is_preempt_requested():
            time.sleep(0.02)
        self.move_base.set_preempted()

    def on_pause(self, _):
        self.paused = True
        self.pauses += 1
        return EmptyResponse()

    def on_resume(self, _):
        self.paused = False
        return EmptyResponse()

    def test_requests_while_driving(self):
        rospy.init_node("navigator_frontier_check")
        self.precompute = rospy.get_param("~precompute")
        navigator_fakes.serve_fakes(self)
        final = navigator_fakes.wait_until_finished(self.statuses)
        self.assertIsNotNone(final, "the navigator did not finish")
        self.assertEqual(final.termination, "no_frontiers")
        self.assertEqual(final.goals_selected, 2)
        self.assertEqual(self.sent, [GOAL_A, GOAL_B])
        flags = [r.frontiers_only for r in self.requests]
        if self.precompute:
            self.assertEqual(flags, [False] * len(flags))
            self.assertEqual(len(flags), 4)  # A; B (switch); NO_FRONTIERS while driving B; NO_FRONTIERS idle
        else:
            # A, two checks seeing A's frontier, the check without it, B at once, checks until
            # NO_FRONTIERS, then the full request from where the robot stopped.
            self.assertEqual(flags[:5], [False, True, True, True, False])
            self.assertEqual(flags[-2:], [True, False])
            self.assertEqual(flags[5:-1], [True] * (len(flags) - 6))
            # Layout calls are counted for the full requests only.
            self.assertEqual(final.layout_calls, flags.count(False))
        self.assertTrue(all(self.paused_at_request), "a request ran with the clock going")
        self.assertFalse(self.paused, "the clock was left paused")
        with open(os.path.join(rospy.get_param("/navigator/results_dir"), "goals.csv")) as f:
            outcomes = [g["outcome"] for g in csv.DictReader(f)]
        self.assertEqual(outcomes, ["preempted", "preempted"])


if __name__ == "__main__":
    rostest.rosrun("partial_map", "navigator_frontier_check", NavigatorFrontierCheckTest)
