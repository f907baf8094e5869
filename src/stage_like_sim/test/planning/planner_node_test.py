#!/usr/bin/env python3
"""rostest for the planner node with a fake robot: the test publishes a latched /map of two rooms,
integrates /cmd_vel as a perfect differential-drive robot and broadcasts map -> base_link."""
import math
import threading
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped, TransformStamped, Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid, Path
from nav_msgs.srv import GetPlan, GetPlanRequest

RES = 0.1
W, H = 81, 31  # two 4 x 3 m rooms, a 0.8 m door at x = 4 m


def two_rooms():
    data = [0] * (W * H)
    for y in range(H):
        for x in range(W):
            border = x in (0, W - 1) or y in (0, H - 1)
            wall = x == 40 and not 11 <= y <= 18
            if border or wall:
                data[y * W + x] = 100
    msg = OccupancyGrid()
    msg.header.frame_id = 'map'
    msg.info.resolution = RES
    msg.info.width, msg.info.height = W, H
    msg.info.origin.orientation.w = 1.0
    msg.data = data
    return msg


def goal_at(x, y, yaw=0.0, frame='map'):
    g = MoveBaseGoal()
    g.target_pose.header.frame_id = frame
    g.target_pose.header.stamp = rospy.Time.now()
    g.target_pose.pose.position.x, g.target_pose.pose.position.y = x, y
    g.target_pose.pose.orientation.z, g.target_pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return g


class FakeRobot:
    def __init__(self, x, y, yaw):
        self.x, self.y, self.yaw = x, y, yaw
        self.cmd = Twist()
        self.lock = threading.Lock()
        self.tf = tf2_ros.TransformBroadcaster()
        rospy.Subscriber('/cmd_vel', Twist, self.on_cmd)
        rospy.Timer(rospy.Duration(0.02), self.tick)

    def on_cmd(self, msg):
        with self.lock:
            self.cmd = msg

    def tick(self, _):
        with self.lock:
            dt = 0.02
            self.x += self.cmd.linear.x * dt * math.cos(self.yaw)
            self.y += self.cmd.linear.x * dt * math.sin(self.yaw)
            self.yaw += self.cmd.angular.z * dt
            t = TransformStamped()
            t.header.stamp = rospy.Time.now()
            t.header.frame_id, t.child_frame_id = 'map', 'base_link'
            t.transform.translation.x, t.transform.translation.y = self.x, self.y
            t.transform.rotation.z, t.transform.rotation.w = math.sin(self.yaw / 2), math.cos(self.yaw / 2)
        self.tf.sendTransform(t)


class PlannerNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('planner_node_test')
        cls.map_pub = rospy.Publisher('/map', OccupancyGrid, queue_size=1, latch=True)
        cls.map_pub.publish(two_rooms())
        cls.robot = FakeRobot(1.0, 1.5, 0.0)
        cls.plans = []
        rospy.Subscriber('/move_base/plan', Path, cls.plans.append)
        cls.client = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        assert cls.client.wait_for_server(rospy.Duration(30.0)), 'no move_base action server'

    def test_1_goal_in_next_room_succeeds(self):
        self.client.send_goal(goal_at(6.5, 2.0, math.pi / 2))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(60.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())
        self.assertLess(math.hypot(self.robot.x - 6.5, self.robot.y - 2.0), 0.3)
        self.assertTrue(self.plans, 'no plan published on /move_base/plan')
        self.assertEqual(self.plans[-1].header.frame_id, 'map')
        self.assertGreater(max(len(p.poses) for p in self.plans), 50)  # the first plan spans both rooms

    def test_2_goal_in_wall_is_aborted_with_reason(self):
        self.client.send_goal(goal_at(4.05, 0.5))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(20.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        self.assertIn('obstacle', self.client.get_goal_status_text())

    def test_3_new_goal_preempts_and_cancel_preempts(self):
        self.client.send_goal(goal_at(1.0, 1.0))
        rospy.sleep(1.0)
        first = actionlib.SimpleActionClient('move_base', MoveBaseAction)
        first.wait_for_server(rospy.Duration(5.0))
        # A second client sends a new goal: the first one must end PREEMPTED.
        first.send_goal(goal_at(1.5, 2.5))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        rospy.sleep(0.5)
        first.cancel_goal()
        self.assertTrue(first.wait_for_result(rospy.Duration(10.0)))
        self.assertEqual(first.get_state(), GoalStatus.PREEMPTED)

    def test_4_make_plan_service(self):
        rospy.wait_for_service('/move_base/make_plan', 10.0)
        make_plan = rospy.ServiceProxy('/move_base/make_plan', GetPlan)
        req = GetPlanRequest()
        req.start = PoseStamped()  # empty frame: from the robot
        req.goal.header.frame_id = 'map'
        req.goal.pose.position.x, req.goal.pose.position.y = 7.0, 1.0
        req.goal.pose.orientation.w = 1.0
        from_robot = make_plan(req).plan
        self.assertGreater(len(from_robot.poses), 1)
        self.assertLess(math.hypot(from_robot.poses[0].pose.position.x - self.robot.x,
                                   from_robot.poses[0].pose.position.y - self.robot.y), 0.15)
        req.start.header.frame_id = 'map'
        req.start.pose.position.x, req.start.pose.position.y = 1.0, 1.5
        req.start.pose.orientation.w = 1.0
        plan = make_plan(req).plan
        self.assertGreater(len(plan.poses), 30)
        last = plan.poses[-1].pose.position
        self.assertAlmostEqual(last.x, 7.0, places=3)
        # Every pose keeps the robot radius from the walls: nothing within 0.2 m of the door frame.
        for p in plan.poses:
            x, y = p.pose.position.x, p.pose.position.y
            if 3.9 < x < 4.2:
                self.assertTrue(1.3 <= y <= 1.7, 'plan leaves the door middle: (%.2f, %.2f)' % (x, y))
        # A goal in the wall yields an empty plan and the node survives.
        req.goal.pose.position.x, req.goal.pose.position.y = 4.05, 0.5
        self.assertEqual(len(make_plan(req).plan.poses), 0)
        req.goal.pose.orientation.w = 0.0  # invalid quaternion: refused, node still alive
        self.assertEqual(len(make_plan(req).plan.poses), 0)

    def test_5_goal_in_unknown_frame_is_aborted(self):
        self.client.send_goal(goal_at(2.0, 2.0, frame='nowhere'))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        self.assertIn('transform', self.client.get_goal_status_text())

    def test_5b_simple_goal_topic_starts_a_goal(self):
        status = []
        from actionlib_msgs.msg import GoalStatusArray
        sub = rospy.Subscriber('/move_base/status', GoalStatusArray, lambda m: status.extend(m.status_list))
        pub = rospy.Publisher('/move_base_simple/goal', PoseStamped, queue_size=1, latch=True)
        goal = PoseStamped()
        goal.header.frame_id = 'map'
        goal.pose.position.x, goal.pose.position.y = self.robot.x + 0.1, self.robot.y
        goal.pose.orientation.w = 1.0
        sent = rospy.Time.now()
        pub.publish(goal)
        # Only goals the server accepted after this publish count (the status list keeps old ones).
        done = lambda: any(s.status == GoalStatus.SUCCEEDED and s.goal_id.stamp >= sent for s in status)
        deadline = rospy.Time.now() + rospy.Duration(15.0)
        while rospy.Time.now() < deadline and not done():
            rospy.sleep(0.1)
        sub.unregister()
        self.assertTrue(done(), status[-1:] if status else 'no status')

    def test_6_costmap_is_published(self):
        cm = rospy.wait_for_message('/move_base/global_costmap/costmap', OccupancyGrid, 10.0)
        self.assertEqual((cm.info.width, cm.info.height), (W, H))
        at = lambda x, y: cm.data[y * W + x]
        self.assertEqual(at(40, 5), 100)   # the wall
        self.assertEqual(at(39, 5), 99)    # inscribed next to it
        self.assertEqual(at(20, 15), 0)    # the middle of the left room
        self.assertTrue(1 <= at(37, 5) <= 98, at(37, 5))  # inflated, 0.25 m from the wall

    def test_7_malformed_map_is_ignored(self):
        bad = two_rooms()
        bad.data = bad.data[:-7]  # fewer values than cells
        self.map_pub.publish(bad)
        rospy.sleep(0.3)
        empty = OccupancyGrid()
        empty.header.frame_id = 'map'
        self.map_pub.publish(empty)
        rospy.sleep(0.5)
        # The node is alive and still plans on the last good map.
        make_plan = rospy.ServiceProxy('/move_base/make_plan', GetPlan)
        req = GetPlanRequest()
        req.start.header.frame_id = req.goal.header.frame_id = 'map'
        req.start.pose.position.x, req.start.pose.position.y = 1.0, 1.5
        req.goal.pose.position.x, req.goal.pose.position.y = 7.0, 1.0
        req.start.pose.orientation.w = req.goal.pose.orientation.w = 1.0
        self.assertGreater(len(make_plan(req).plan.poses), 30)
        self.map_pub.publish(two_rooms())


if __name__ == '__main__':
    rostest.rosrun('stage_like_sim', 'planner_node', PlannerNodeTest)
