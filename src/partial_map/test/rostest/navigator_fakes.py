"""The world the navigator rostests fake around it: a 2 m x 2 m map whose upper half is still unknown
(published latched on /map), the robot at (1, 1) (static tf map -> base_link), and the simulator's
ground truth (all 400 cells reachable, start at the origin)."""
import rospy
import tf2_ros
from explore_msgs.srv import GetGroundTruthResponse
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import OccupancyGrid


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
