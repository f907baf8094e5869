#!/usr/bin/env python3
"""rostest of the navigation bring-up (simulator + map source + planner) on a bundled world.

Drives to goals given in the world frame (converted to the map frame through the simulator's start
pose, as Stage + gmapping users do), checks SUCCEEDED and the ground-truth pose; sends a goal inside
a wall and expects ABORTED with a reason; with ~check_map, checks that the occupied cells of /map
lie within one cell of the ground-truth walls."""
import math
import sys
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from explore_msgs.srv import GetGroundTruth
from geometry_msgs.msg import PoseStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid, Odometry


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class Navigation(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('navigation_test')
        cls.goals = rospy.get_param('~goals')            # [[x, y], ...] world frame
        cls.wall_goal = rospy.get_param('~wall_goal')    # [x, y] world frame, inside a wall
        cls.goal_timeout = rospy.get_param('~goal_timeout', 120.0)  # simulated seconds per goal
        cls.tolerance = rospy.get_param('~pose_tolerance', 0.5)     # m, ground truth vs goal
        cls.truth_pose = None
        cls.map = None
        rospy.Subscriber('/base_pose_ground_truth', Odometry, cls.on_truth)
        rospy.Subscriber('/map', OccupancyGrid, cls.on_map)
        # Waits in wall time: with a fast simulator, simulated-time timeouts pass in a blink.
        start = rospy.wait_for_message('/simulator/start_pose', PoseStamped, 30.0)
        cls.x0, cls.y0, cls.yaw0 = start.pose.position.x, start.pose.position.y, yaw_of(start.pose.orientation)
        cls.client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        deadline = time.time() + 60.0
        while not cls.client.wait_for_server(rospy.Duration(0.1)) and time.time() < deadline:
            time.sleep(0.1)
        assert cls.client.wait_for_server(rospy.Duration(0.1)), 'no move_base action server'
        deadline = time.time() + 30.0
        while cls.map is None and time.time() < deadline and not rospy.is_shutdown():
            time.sleep(0.1)
        assert cls.map is not None, 'no /map'

    @classmethod
    def on_truth(cls, msg):
        cls.truth_pose = msg.pose.pose

    @classmethod
    def on_map(cls, msg):
        cls.map = msg

    def world_to_map(self, x, y):
        dx, dy = x - self.x0, y - self.y0
        c, s = math.cos(self.yaw0), math.sin(self.yaw0)
        return c * dx + s * dy, -s * dx + c * dy

    def send(self, x, y):
        g = MoveBaseGoal()
        g.target_pose.header.frame_id = 'map'
        g.target_pose.header.stamp = rospy.Time.now()
        g.target_pose.pose.position.x, g.target_pose.pose.position.y = self.world_to_map(x, y)
        g.target_pose.pose.orientation.w = 1.0
        self.client.send_goal(g)
        finished = self.client.wait_for_result(rospy.Duration(self.goal_timeout))
        return finished, self.client.get_state(), self.client.get_goal_status_text()

    def test_1_goals_across_rooms_succeed(self):
        for x, y in self.goals:
            finished, state, text = self.send(x, y)
            self.assertTrue(finished, 'goal (%.2f, %.2f) not finished in %.0f s' % (x, y, self.goal_timeout))
            self.assertEqual(state, GoalStatus.SUCCEEDED, 'goal (%.2f, %.2f): %s' % (x, y, text))
            time.sleep(0.2)  # let the last ground-truth message arrive
            p = self.truth_pose.position
            err = math.hypot(p.x - x, p.y - y)
            rospy.loginfo('goal (%.2f, %.2f) reached; ground truth (%.2f, %.2f), error %.3f m', x, y, p.x, p.y, err)
            self.assertLess(err, self.tolerance)

    def test_2_goal_in_wall_is_aborted(self):
        x, y = self.wall_goal
        finished, state, text = self.send(x, y)
        self.assertTrue(finished)
        self.assertEqual(state, GoalStatus.ABORTED, text)
        rospy.loginfo('goal in the wall: %s', text)
        self.assertIn('obstacle', text)


class NavigationAndMap(Navigation):
    def test_3_map_matches_ground_truth_walls(self):
        truth = rospy.ServiceProxy('/simulator/ground_truth', GetGroundTruth)().reachable
        m = self.map
        tw, th, tr = truth.info.width, truth.info.height, truth.info.resolution
        tx0, ty0 = truth.info.origin.position.x, truth.info.origin.position.y
        c, s = math.cos(self.yaw0), math.sin(self.yaw0)
        occupied = matched = 0
        for j in range(m.info.height):
            for i in range(m.info.width):
                if m.data[j * m.info.width + i] < 65:
                    continue
                occupied += 1
                mx = m.info.origin.position.x + (i + 0.5) * m.info.resolution
                my = m.info.origin.position.y + (j + 0.5) * m.info.resolution
                wx, wy = self.x0 + c * mx - s * my, self.y0 + s * mx + c * my
                ci, cj = int(math.floor((wx - tx0) / tr)), int(math.floor((wy - ty0) / tr))
                # Within one cell: the true obstacle cell containing the point or one of its 8 neighbours.
                hit = any(0 <= ci + di < tw and 0 <= cj + dj < th and truth.data[(cj + dj) * tw + ci + di] >= 65
                          for di in (-1, 0, 1) for dj in (-1, 0, 1))
                matched += hit
        ratio = matched / float(max(occupied, 1))
        rospy.loginfo('map check: %d occupied cells, %d (%.1f %%) within one cell of a true wall',
                      occupied, matched, 100.0 * ratio)
        self.assertGreater(occupied, 300, 'too little of the map was observed')
        self.assertGreaterEqual(ratio, rospy.get_param('~map_match_ratio', 0.95))


if __name__ == '__main__':
    rospy.init_node('navigation_test', anonymous=False)
    check_map = rospy.get_param('~check_map', True)
    rostest.rosrun('stage_like_sim', 'navigation', NavigationAndMap if check_map else Navigation, sys.argv)
