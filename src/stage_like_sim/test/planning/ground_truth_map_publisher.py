#!/usr/bin/env python3
"""Test helper standing in for a perfect SLAM: publishes the simulator's ground-truth grid as a
latched /map in the map frame, and map -> odom computed from /base_pose_ground_truth and /odom so
that map -> base_link is the true pose relative to the start. Lets the planner be tested with the
simulator independently of grid_slam's map and localization quality."""
import math

import rospy
import tf2_ros
from explore_msgs.srv import GetGroundTruth
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import OccupancyGrid, Odometry


def pose2d(p):
    q = p.orientation
    return p.position.x, p.position.y, math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def compose(a, b):
    c, s = math.cos(a[2]), math.sin(a[2])
    return a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2]


def inverse(a):
    c, s = math.cos(a[2]), math.sin(a[2])
    return -c * a[0] - s * a[1], s * a[0] - c * a[1], -a[2]


class GroundTruthMap:
    def __init__(self):
        rospy.wait_for_service('/simulator/ground_truth', 30.0)
        truth = rospy.ServiceProxy('/simulator/ground_truth', GetGroundTruth)()
        self.start = pose2d(truth.start_pose)
        if abs(self.start[2]) > 1e-6:
            raise RuntimeError('only start poses with yaw 0 are supported (got %.3f)' % self.start[2])
        grid = truth.reachable
        out = OccupancyGrid()
        out.header.frame_id = 'map'
        out.header.stamp = rospy.Time.now()
        out.info = grid.info
        out.info.origin.position.x = grid.info.origin.position.x - self.start[0]
        out.info.origin.position.y = grid.info.origin.position.y - self.start[1]
        out.data = [100 if v >= 65 else 0 for v in grid.data]  # unreachable free space is free here
        self.map_pub = rospy.Publisher('/map', OccupancyGrid, queue_size=1, latch=True)
        self.map_pub.publish(out)
        self.odom = {}
        self.tf = tf2_ros.TransformBroadcaster()
        rospy.Subscriber('/odom', Odometry, self.on_odom, queue_size=50)
        rospy.Subscriber('/base_pose_ground_truth', Odometry, self.on_truth, queue_size=50)

    def on_odom(self, msg):
        self.odom[msg.header.stamp] = pose2d(msg.pose.pose)
        if len(self.odom) > 200:
            for k in sorted(self.odom)[:100]:
                del self.odom[k]

    def on_truth(self, msg):
        odom = self.odom.get(msg.header.stamp)
        if odom is None:
            return
        true_in_map = compose(inverse(self.start), pose2d(msg.pose.pose))
        map_to_odom = compose(true_in_map, inverse(odom))
        t = TransformStamped()
        t.header.stamp = msg.header.stamp
        t.header.frame_id, t.child_frame_id = 'map', 'odom'
        t.transform.translation.x, t.transform.translation.y = map_to_odom[0], map_to_odom[1]
        t.transform.rotation.z, t.transform.rotation.w = math.sin(map_to_odom[2] / 2), math.cos(map_to_odom[2] / 2)
        self.tf.sendTransform(t)


if __name__ == '__main__':
    rospy.init_node('ground_truth_map_publisher')
    GroundTruthMap()
    rospy.spin()
