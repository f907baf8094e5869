"""The world the navigator rostests fake around it: a 2 m x 2 m map whose upper half is still unknown
(published latched on /map), the robot at (1, 1) (static tf map -> base_link), and the simulator's
ground truth (all 400 cells reachable, start at the origin)."""
import time

import actionlib
import rospy
import tf2_ros
from explore_msgs.msg import ExplorationStatus
from explore_msgs.srv import GetGroundTruth, GetGroundTruthResponse, GetNextGoal
from geometry_msgs.msg import TransformStamped
from move_base_msgs.msg import MoveBaseAction
from nav_msgs.msg import OccupancyGrid
from std_srvs.srv import Empty


def grid(w, h, value):
    g = OccupancyGrid()
    g.header.frame_id = "map"
    g.info.resolution = 0.1
    g.info.width, g.info.height = w, h
    g.info.origin.orientation.w = 1.0
    g.data = [value] * (w * h)
    return g


def ground_truth(_request=None):
    res = GetGroundTruthResponse()
    res.reachable = grid(20, 20, 0)  # world frame; the robot starts at the origin
    res.start_pose.orientation.w = 1.0
    res.reachable_area_m2 = 4.0
    return res


def publish_robot_and_half_known_map():
    """Returns the broadcaster and the publisher: keep them alive for the whole test."""
    broadcaster = tf2_ros.StaticTransformBroadcaster()
    t = TransformStamped()
    t.header.stamp = rospy.Time.now()
    t.header.frame_id, t.child_frame_id = "map", "base_link"
    t.transform.translation.x = t.transform.translation.y = 1.0
    t.transform.rotation.w = 1.0
    broadcaster.sendTransform(t)
    half = grid(20, 20, 0)  # map frame = world frame here; the upper half is still unknown
    half.data = [0] * 200 + [-1] * 200
    publisher = rospy.Publisher("/map", OccupancyGrid, queue_size=1, latch=True)
    publisher.publish(half)
    return broadcaster, publisher


def serve_fakes(test):
    """move_base (test.on_move_base, as test.move_base), exploration/next_goal (test.on_next_goal), the
    simulator's pause / resume (test.on_pause / test.on_resume) and ground truth, /exploration/status
    into test.statuses, the map and the robot."""
    test.move_base = actionlib.SimpleActionServer("move_base", MoveBaseAction, test.on_move_base, auto_start=False)
    test.move_base.start()
    test.fake_services = [
        rospy.Service("/exploration/next_goal", GetNextGoal, test.on_next_goal),
        rospy.Service("/simulator/pause", Empty, test.on_pause),
        rospy.Service("/simulator/resume", Empty, test.on_resume),
        rospy.Service("/simulator/ground_truth", GetGroundTruth, ground_truth)]
    test.status_sub = rospy.Subscriber("/exploration/status", ExplorationStatus, test.statuses.append)
    test.fakes = publish_robot_and_half_known_map()


def wait_until_finished(statuses, timeout=40.0):
    """The last status once it names a termination (None after `timeout` wall seconds)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and not (statuses and statuses[-1].termination):
        time.sleep(0.1)
    return statuses[-1] if statuses and statuses[-1].termination else None
