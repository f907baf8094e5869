#!/usr/bin/env python3
"""rostest: the exploration node's next_goal service on hand-made maps, with a fake layout service
whose answers (good, error, too slow, early stop) the test controls."""
import time
import unittest

import numpy as np
import rospy
import rostest
from explore_msgs.msg import FrontierGain, Room
from explore_msgs.srv import GetNextGoal, GetNextGoalRequest, GetNextGoalResponse, PredictLayout, PredictLayoutResponse
from geometry_msgs.msg import Point, Point32, Polygon, PoseStamped
from nav_msgs.msg import OccupancyGrid
from visualization_msgs.msg import MarkerArray

RES = 0.1


def corridor_map():
    """A 4 m x 0.8 m corridor: a small opening in the floor near the left end (x ~ 0.25 m), and the
    right end open onto unknown space (x >= 4 m)."""
    w, h = 50, 10
    g = np.full((h, w), -1, dtype=np.int8)
    g[0, :40] = 100
    g[h - 1, :40] = 100
    g[:, 0] = 100
    g[1:h - 1, 1:40] = 0
    g[0, 2:4] = -1  # the opening in the floor
    msg = OccupancyGrid()
    msg.header.frame_id = "map"
    msg.info.resolution = RES
    msg.info.width, msg.info.height = w, h
    msg.info.origin.orientation.w = 1.0
    msg.data = g.flatten().tolist()
    return msg


def robot_at(x, y):
    p = PoseStamped()
    p.header.frame_id = "map"
    p.pose.position.x, p.pose.position.y = x, y
    p.pose.orientation.w = 1.0
    return p


class ExplorationNodeTest(unittest.TestCase):
    mode = "ok"
    layout_requests = []

    @classmethod
    def setUpClass(cls):
        rospy.init_node("exploration_node_check")
        cls.markers = []
        rospy.Subscriber("/exploration/markers", MarkerArray, lambda m: cls.markers.append(m))
        rospy.Service("/fake_analyzer/predict_layout", PredictLayout, cls.fake_layout)
        rospy.wait_for_service("/exploration/next_goal", timeout=30)
        cls.next_goal = rospy.ServiceProxy("/exploration/next_goal", GetNextGoal)

    @classmethod
    def fake_layout(cls, req):
        cls.layout_requests.append(req)
        res = PredictLayoutResponse()
        if cls.mode == "error":
            res.error = "map too small to analyse"
            return res
        if cls.mode == "slow":
            time.sleep(3.0)
        # Tie only the small floor opening (the left frontier) to a partial room of 6 m^2.
        for f in req.frontiers:
            if f.candidate.x < 1.0:
                res.gains.append(FrontierGain(frontier_id=f.id, gain=6.0, distance=-1.0, utility=0.0, evaluated=True))
        if cls.mode == "rooms":
            # Two partial rooms: A around the floor opening, B the corridor the robot stands in, open at
            # its right end (tied to the right frontier).
            for f in req.frontiers:
                if f.candidate.x > 3.0:
                    res.gains.append(FrontierGain(frontier_id=f.id, gain=0.1, distance=-1.0, utility=0.0, evaluated=True))
            for k, (x0, x1) in enumerate([(0.0, 1.0), (1.0, 5.0)]):
                tied = [g.frontier_id for g in res.gains
                        if (next(f.candidate.x for f in req.frontiers if f.id == g.frontier_id) < 1.0) == (k == 0)]
                ring = [Point32(x=x0, y=-0.5), Point32(x=x1, y=-0.5), Point32(x=x1, y=1.5), Point32(x=x0, y=1.5)]
                res.rooms.append(Room(id=k, polygon=Polygon(points=ring), observed_polygon=Polygon(points=ring),
                                      partial=True, predicted=False, frontier_id=tied[0] if tied else -1,
                                      real_area=1.0, external_area=1.0))
        res.early_stop = cls.mode == "early_stop"
        return res

    def request(self, strategy="", blacklist=(), robot=(2.0, 0.5)):
        req = GetNextGoalRequest(map=corridor_map(), robot_pose=robot_at(*robot), strategy=strategy,
                                 blacklist=list(blacklist))
        return self.next_goal(req)

    def frontier_x(self, res, fid):
        return next(f.candidate.x for f in res.frontiers if f.id == fid)

    def test_nbv_prefers_the_big_unknown_area(self):
        res = self.request("nbv")
        self.assertEqual(res.status, GetNextGoalResponse.GOAL)
        self.assertEqual(len(res.frontiers), 2)
        self.assertTrue(all(g.evaluated for g in res.gains))
        self.assertGreater(res.goal.pose.position.x, 3.5)
        self.assertLess(res.layout_latency_s, 0.0)  # the layout service is not called
        self.assertFalse(res.fallback)

    def test_layout_uses_the_predicted_room(self):
        ExplorationNodeTest.mode = "ok"
        res = self.request("layout")
        self.assertEqual(res.status, GetNextGoalResponse.GOAL)
        self.assertFalse(res.fallback, res.fallback_reason)
        self.assertLess(self.frontier_x(res, res.chosen_frontier_id), 1.0)
        self.assertLess(res.goal.pose.position.x, 1.0)
        self.assertGreaterEqual(res.layout_latency_s, 0.0)
        untied = [g for g in res.gains if g.frontier_id != res.chosen_frontier_id]
        self.assertTrue(untied and not any(g.evaluated for g in untied))
        self.assertEqual(len(self.layout_requests[-1].frontiers), 2)

    def test_room_first_finishes_the_room_of_the_robot(self):
        """The room polygons reach the strategy: the robot stands in room B, so layout_room_first takes
        B's frontier, though A's is nearer and has the larger predicted area (without the polygons the
        robot would be in no room and take the nearest partial room, A)."""
        ExplorationNodeTest.mode = "rooms"
        res = self.request("layout_room_first", robot=(1.2, 0.5))
        self.assertEqual(res.status, GetNextGoalResponse.GOAL)
        self.assertFalse(res.fallback, res.fallback_reason)
        self.assertGreater(self.frontier_x(res, res.chosen_frontier_id), 3.5)
        left = [g for g in res.gains if self.frontier_x(res, g.frontier_id) < 1.0]
        self.assertTrue(left and not any(g.evaluated for g in left))
        both = self.request("layout_gain", robot=(1.2, 0.5))
        self.assertFalse(both.fallback, both.fallback_reason)
        self.assertTrue(all(g.evaluated for g in both.gains))
        ExplorationNodeTest.mode = "error"
        failed = self.request("layout_room_first", robot=(1.2, 0.5))
        self.assertTrue(failed.fallback)
        self.assertIn("map too small", failed.fallback_reason)

    def test_analyzer_error_falls_back_to_nbv(self):
        ExplorationNodeTest.mode = "error"
        res = self.request("layout")
        self.assertEqual(res.status, GetNextGoalResponse.GOAL)
        self.assertTrue(res.fallback)
        self.assertIn("map too small", res.fallback_reason)
        self.assertGreater(res.goal.pose.position.x, 3.5)

    def test_analyzer_timeout_falls_back_in_time(self):
        ExplorationNodeTest.mode = "slow"
        t0 = time.monotonic()
        res = self.request("layout")
        self.assertLess(time.monotonic() - t0, 2.5)
        self.assertTrue(res.fallback)
        self.assertIn("within", res.fallback_reason)
        time.sleep(2.5)  # let the abandoned call finish before the next test

    def test_early_stop_only_with_layout_es(self):
        ExplorationNodeTest.mode = "early_stop"
        self.assertEqual(self.request("layout_es").status, GetNextGoalResponse.EARLY_STOP)
        self.assertEqual(self.request("layout").status, GetNextGoalResponse.GOAL)

    def test_layout_early_stop_reports_the_rule(self):
        """layout reports the §4.4 rule without stopping; nbv_es stops on it with nbv's goals
        otherwise; nbv never calls the layout."""
        ExplorationNodeTest.mode = "early_stop"
        layout = self.request("layout")
        self.assertEqual(layout.status, GetNextGoalResponse.GOAL)
        self.assertTrue(layout.layout_early_stop)
        stopped = self.request("nbv_es")
        self.assertEqual(stopped.status, GetNextGoalResponse.EARLY_STOP)
        self.assertTrue(stopped.layout_early_stop)
        self.assertGreaterEqual(stopped.layout_latency_s, 0.0)
        ExplorationNodeTest.mode = "ok"
        self.assertFalse(self.request("layout").layout_early_stop)
        going = self.request("nbv_es")
        self.assertEqual(going.status, GetNextGoalResponse.GOAL)
        self.assertFalse(going.layout_early_stop)
        self.assertFalse(going.fallback, going.fallback_reason)
        self.assertGreater(going.goal.pose.position.x, 3.5)  # nbv's goal, not the layout's room
        nbv = self.request("nbv")
        self.assertFalse(nbv.layout_early_stop)
        self.assertEqual(going.chosen_frontier_id, nbv.chosen_frontier_id)
        ExplorationNodeTest.mode = "error"
        failed = self.request("nbv_es")
        self.assertEqual(failed.status, GetNextGoalResponse.GOAL)
        self.assertTrue(failed.fallback)
        self.assertIn("map too small", failed.fallback_reason)
        self.assertFalse(failed.layout_early_stop)

    def test_frontiers_only_skips_the_strategy_and_the_layout(self):
        ExplorationNodeTest.mode = "early_stop"  # a layout call would end in EARLY_STOP
        calls = len(self.layout_requests)
        req = GetNextGoalRequest(map=corridor_map(), robot_pose=robot_at(2.0, 0.5), strategy="layout_es",
                                 frontiers_only=True)
        res = self.next_goal(req)
        self.assertEqual(res.status, GetNextGoalResponse.GOAL)
        self.assertEqual(len(res.frontiers), 2)
        self.assertEqual(len(res.gains), 0)
        self.assertEqual(res.chosen_frontier_id, -1)
        self.assertLess(res.layout_latency_s, 0.0)
        self.assertEqual(len(self.layout_requests), calls)
        # The blacklist applies as for a goal request; with both frontiers excluded nothing is left.
        req.blacklist = [Point(x=f.candidate.x, y=f.candidate.y) for f in res.frontiers]
        self.assertEqual(self.next_goal(req).status, GetNextGoalResponse.NO_FRONTIERS)

    def test_frontier_rules_drop_the_opening_with_a_reason(self):
        """With the default rules the 2-cell floor opening is too small (0.2 m < 0.3 m): dropped, with its
        reason and properties, by goal requests and frontier checks alike; the open end stays a goal."""
        rospy.wait_for_service("/exploration_rules/next_goal", timeout=30)
        rules = rospy.ServiceProxy("/exploration_rules/next_goal", GetNextGoal)
        for only in (False, True):
            res = rules(GetNextGoalRequest(map=corridor_map(), robot_pose=robot_at(2.0, 0.5), frontiers_only=only))
            self.assertEqual(res.status, GetNextGoalResponse.GOAL)
            self.assertEqual(len(res.frontiers), 1, only)
            self.assertGreater(res.frontiers[0].candidate.x, 3.5)
            self.assertEqual(len(res.dropped_frontiers), 1)
            self.assertEqual(len(res.dropped_properties), 1)
            self.assertEqual(res.dropped_properties[0].dropped_reason, "too_small")
            self.assertEqual(res.dropped_properties[0].cells, 2)
            self.assertLess(res.dropped_frontiers[0].candidate.x, 1.0)
            if not only:
                self.assertEqual(len(res.properties), 1)
                self.assertGreater(res.goal.pose.position.x, 3.5)

    def test_blacklisted_goal_is_not_chosen_again(self):
        first = self.request("nbv")
        failed = Point(x=first.goal.pose.position.x, y=first.goal.pose.position.y)
        second = self.request("nbv", blacklist=[failed])
        self.assertEqual(second.status, GetNextGoalResponse.GOAL)
        self.assertGreater(abs(second.goal.pose.position.x - failed.x) + abs(second.goal.pose.position.y - failed.y), 0.5)
        self.assertEqual(len(second.frontiers), 1)

    def test_bad_requests_get_an_error_and_the_node_survives(self):
        bad = GetNextGoalRequest(map=OccupancyGrid(), robot_pose=robot_at(0, 0))
        with self.assertRaises(rospy.ServiceException):
            self.next_goal(bad)
        broken = corridor_map()
        broken.data = broken.data[:-5]
        with self.assertRaises(rospy.ServiceException):
            self.next_goal(GetNextGoalRequest(map=broken, robot_pose=robot_at(2.0, 0.5)))
        with self.assertRaises(rospy.ServiceException):
            self.request("no_such_strategy")
        with self.assertRaises(rospy.ServiceException):  # robot outside the map
            self.next_goal(GetNextGoalRequest(map=corridor_map(), robot_pose=robot_at(-5.0, -5.0), strategy="nbv"))
        # A robot deep in unknown space (no free cell within 0.5 m): no goal, no crash.
        lost = self.next_goal(GetNextGoalRequest(map=corridor_map(), robot_pose=robot_at(4.9, 0.5), strategy="nbv"))
        self.assertEqual(lost.status, GetNextGoalResponse.NO_FRONTIERS)
        self.assertEqual(self.request("nbv").status, GetNextGoalResponse.GOAL)

    def test_markers_show_frontiers_and_goal(self):
        self.request("nbv")
        deadline = time.monotonic() + 5
        while time.monotonic() < deadline and not self.markers:
            time.sleep(0.1)
        self.assertTrue(self.markers)
        namespaces = {m.ns for m in self.markers[-1].markers}
        self.assertTrue({"frontiers", "candidates", "goal"} <= namespaces, namespaces)


if __name__ == "__main__":
    rostest.rosrun("partial_map", "exploration_node", ExplorationNodeTest)
