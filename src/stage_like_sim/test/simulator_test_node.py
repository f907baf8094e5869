#!/usr/bin/env python3
"""rostest of the simulator node on test/world/fixtures/simple.world.

The robot starts at (-5, 0, 0) in a 19.6 m x 11.6 m room pair (walls at
x = +-9.8, y = +-5.8, a dividing wall at x = +-0.2 with a door |y| < 0.5);
its 270 deg, 541-beam, 10 m laser sits 0.1 m ahead of base_link.
"""
import math
import os
import subprocess
import tempfile
import threading
import time
import unittest

import rospy
import rostest
import roslib.packages
import tf2_ros
from geometry_msgs.msg import PoseStamped, Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Bool
from std_srvs.srv import Empty
from explore_msgs.srv import GetGroundTruth, MeasureMapAlignment
from nav_msgs.msg import OccupancyGrid

PKG = "stage_like_sim"


class Recorder:
    """Keeps the latest message of each topic and counts arrivals (wall-clock stamped)."""

    def __init__(self):
        self.lock = threading.Lock()
        self.latest = {}
        self.count = {}
        self.clock_samples = []
        for topic, typ in (("/clock", Clock), ("/scan", LaserScan), ("/odom", Odometry),
                           ("/base_pose_ground_truth", Odometry), ("/stall", Bool)):
            rospy.Subscriber(topic, typ, self._cb, callback_args=topic, queue_size=50)

    def _cb(self, msg, topic):
        with self.lock:
            self.latest[topic] = msg
            self.count[topic] = self.count.get(topic, 0) + 1
            if topic == "/clock":
                self.clock_samples.append((time.monotonic(), msg.clock.to_sec()))

    def get(self, topic, timeout=10.0):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            with self.lock:
                if topic in self.latest:
                    return self.latest[topic]
            time.sleep(0.01)
        raise AssertionError("no message on " + topic)

    def counts(self):
        with self.lock:
            return dict(self.count)


def beam(scan, angle):
    i = int(round((angle - scan.angle_min) / scan.angle_increment))
    return scan.ranges[i]


class SimulatorTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("simulator_test")
        cls.rec = Recorder()
        cls.cmd = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
        cls.tf = tf2_ros.Buffer()
        cls.tfl = tf2_ros.TransformListener(cls.tf)
        cls.rec.get("/clock", 20.0)

    def drive(self, v, w, until, timeout):
        """Publishes (v, w) at 50 Hz wall until until() holds; returns whether it did."""
        end = time.monotonic() + timeout
        t = Twist()
        t.linear.x, t.angular.z = v, w
        ok = False
        while time.monotonic() < end:
            self.cmd.publish(t)
            if until():
                ok = True
                break
            time.sleep(0.02)
        self.cmd.publish(Twist())
        return ok

    def test_1_start_pose_is_latched_in_world_frame(self):
        msg = rospy.wait_for_message("/simulator/start_pose", PoseStamped, timeout=10.0)
        self.assertEqual(msg.header.frame_id, "world")
        self.assertAlmostEqual(msg.pose.position.x, -5.0, places=6)
        self.assertAlmostEqual(msg.pose.position.y, 0.0, places=6)

    def test_2_scan_matches_known_geometry(self):
        scan = self.rec.get("/scan")
        self.assertEqual(scan.header.frame_id, "base_laser")
        self.assertEqual(len(scan.ranges), 541)
        self.assertAlmostEqual(scan.angle_min, -math.radians(135), places=5)
        self.assertAlmostEqual(scan.range_max, 10.0, places=5)
        tol = 0.05  # 5 sigma of the 0.01 m noise
        self.assertAlmostEqual(beam(scan, math.pi / 2), 5.8, delta=tol)     # north wall
        self.assertAlmostEqual(beam(scan, -math.pi / 2), 5.8, delta=tol)    # south wall
        self.assertAlmostEqual(beam(scan, 0.0), 10.0, delta=1e-4)           # through the door: no return
        self.assertAlmostEqual(beam(scan, -3 * math.pi / 4), 4.9 * math.sqrt(2), delta=tol)  # west wall
        self.assertAlmostEqual(beam(scan, math.pi / 4), 4.7 * math.sqrt(2), delta=tol)       # dividing wall

    def test_3_tf_chain(self):
        t = self.tf.lookup_transform("base_link", "base_laser", rospy.Time(0), rospy.Duration(10.0))
        self.assertAlmostEqual(t.transform.translation.x, 0.1, places=6)
        t = self.tf.lookup_transform("odom", "base_laser", rospy.Time(0), rospy.Duration(10.0))
        self.assertLess(abs(t.transform.translation.y), 0.5)
        odom = self.rec.get("/odom")
        self.assertEqual(odom.header.frame_id, "odom")
        self.assertEqual(odom.child_frame_id, "base_link")
        self.assertEqual(self.rec.get("/base_pose_ground_truth").header.frame_id, "world")

    def test_4_clock_runs_at_the_requested_factor(self):
        with self.rec.lock:
            n0 = len(self.rec.clock_samples)
        time.sleep(3.0)
        with self.rec.lock:
            samples = self.rec.clock_samples[n0:]
        self.assertGreater(len(samples), 50)
        (w0, s0), (w1, s1) = samples[0], samples[-1]
        factor = (s1 - s0) / (w1 - w0)
        rospy.loginfo("measured real-time factor %.2f (requested 10)", factor)
        self.assertGreater(factor, 8.0)
        self.assertLess(factor, 12.0)

    def test_5_drive_to_the_east_wall_and_stall(self):
        gt0 = self.rec.get("/base_pose_ground_truth").pose.pose.position
        od0 = self.rec.get("/odom").pose.pose.position
        stalled = self.drive(0.5, 0.0, lambda: self.rec.get("/stall").data, timeout=20.0)
        self.assertTrue(stalled, "never reached the wall")
        time.sleep(0.3)
        gt = self.rec.get("/base_pose_ground_truth").pose.pose.position
        od = self.rec.get("/odom").pose.pose.position
        # Through the door, stopped at contact: 0.2 m (the radius) from the wall at x = 9.8.
        self.assertAlmostEqual(gt.x, 9.6, delta=0.01)
        self.assertAlmostEqual(gt.y, 0.0, delta=1e-6)
        travelled_true = gt.x - gt0.x
        travelled_odom = math.hypot(od.x - od0.x, od.y - od0.y)
        self.assertAlmostEqual(travelled_odom, travelled_true, delta=0.05 * travelled_true)
        self.assertNotAlmostEqual(travelled_odom, travelled_true, places=6)  # odometry is noisy
        scan = self.rec.get("/scan")
        self.assertAlmostEqual(beam(scan, 0.0), 0.1, delta=0.05)  # laser 0.1 m ahead of the centre

    def test_6_pause_stops_time_and_messages(self):
        rospy.wait_for_service("/simulator/pause", 10.0)
        rospy.ServiceProxy("/simulator/pause", Empty)()
        time.sleep(0.3)  # let messages in flight arrive
        c0 = self.rec.counts()
        t0 = self.rec.get("/clock").clock.to_sec()
        time.sleep(1.5)
        c1 = self.rec.counts()
        self.assertEqual(self.rec.get("/clock").clock.to_sec(), t0)
        for topic in ("/clock", "/scan", "/odom", "/base_pose_ground_truth", "/stall", ):
            self.assertEqual(c1.get(topic), c0.get(topic), topic + " published while paused")
        gt = rospy.ServiceProxy("/simulator/ground_truth", GetGroundTruth)()  # services still answer
        self.assertGreater(gt.reachable_area_m2, 0)
        rospy.ServiceProxy("/simulator/resume", Empty)()
        time.sleep(1.0)
        self.assertGreater(self.rec.get("/clock").clock.to_sec(), t0 + 5.0)

    def test_7_ground_truth_service(self):
        rospy.wait_for_service("/simulator/ground_truth", 10.0)
        gt = rospy.ServiceProxy("/simulator/ground_truth", GetGroundTruth)()
        g = gt.reachable
        self.assertEqual(g.header.frame_id, "world")
        self.assertAlmostEqual(g.info.resolution, 0.1, places=5)
        # 194.32 m^2 of free space reachable with a 0.2 m disc, minus unreachable corners.
        self.assertGreater(gt.reachable_area_m2, 194.0)
        self.assertLess(gt.reachable_area_m2, 194.33)
        self.assertAlmostEqual(gt.start_pose.position.x, -5.0, places=6)

        def cell(x, y):
            ix = int((x - g.info.origin.position.x) / g.info.resolution)
            iy = int((y - g.info.origin.position.y) / g.info.resolution)
            return g.data[iy * g.info.width + ix]
        self.assertEqual(cell(-5.0, 0.0), 0)
        self.assertEqual(cell(0.0, 0.0), 0)      # the door
        self.assertEqual(cell(0.0, 3.0), 100)    # the dividing wall
        self.assertEqual(cell(5.0, 4.0), -1)     # the closed room: free but unreachable
        known = sum(1 for v in g.data if v == 0) * g.info.resolution ** 2
        self.assertAlmostEqual(known, gt.reachable_area_m2, delta=0.05 * gt.reachable_area_m2)

    def test_7b_map_alignment_service(self):
        """/simulator/map_alignment: a map cell on a true wall is aligned, one at the start (free, more than
        the robot radius from any wall) is not; a rotated map is refused with a reason."""
        rospy.wait_for_service("/simulator/map_alignment", 10.0)
        gt = rospy.ServiceProxy("/simulator/ground_truth", GetGroundTruth)()
        g, start = gt.reachable, gt.start_pose
        wall = next(i for i, v in enumerate(g.data) if v == 100)
        wx = g.info.origin.position.x + (wall % g.info.width + 0.5) * g.info.resolution
        wy = g.info.origin.position.y + (wall // g.info.width + 0.5) * g.info.resolution
        yaw = 2.0 * math.atan2(start.orientation.z, start.orientation.w)
        c, s = math.cos(yaw), math.sin(yaw)
        dx, dy = wx - start.position.x, wy - start.position.y
        mx, my = c * dx + s * dy, -s * dx + c * dy          # the wall cell's centre in the map frame
        # A one-cell map, moved by its origin: centred on the wall cell, then on the start, then far away.
        res = 0.1
        m = OccupancyGrid()
        m.info.resolution = res
        m.info.width, m.info.height = 1, 1
        m.info.origin.position.x, m.info.origin.position.y = mx - res / 2, my - res / 2
        m.info.origin.orientation.w = 1.0
        m.data = [100]
        call = rospy.ServiceProxy("/simulator/map_alignment", MeasureMapAlignment)
        on_wall = call(map=m)
        self.assertTrue(on_wall.success, on_wall.message)
        self.assertEqual((on_wall.occupied_cells, on_wall.outside_truth), (1, 0))
        self.assertEqual((on_wall.within_1_cell, on_wall.within_2_cells), (1.0, 1.0))
        m.info.origin.position.x, m.info.origin.position.y = -res / 2, -res / 2   # the start, in free space
        at_start = call(map=m)
        self.assertTrue(at_start.success)
        self.assertEqual((at_start.occupied_cells, at_start.within_1_cell), (1, 0.0))
        m.info.origin.position.x = -1000.0                                        # off the ground truth
        far = call(map=m)
        self.assertEqual((far.occupied_cells, far.outside_truth, far.within_2_cells), (1, 1, 0.0))
        m.info.origin.orientation.z, m.info.origin.orientation.w = math.sin(0.2), math.cos(0.2)
        rotated = call(map=m)
        self.assertFalse(rotated.success)
        self.assertIn("rotated", rotated.message)

    def run_bad_world(self, text):
        d = tempfile.mkdtemp()
        src = rospy.get_param("~bad_world_dir")
        os.symlink(os.path.join(src, "rooms.png"), os.path.join(d, "rooms.png"))
        path = os.path.join(d, "bad.world")
        with open(path, "w") as f:
            f.write(text)
        exe = roslib.packages.find_node(PKG, "simulator")[0]
        p = subprocess.run([exe, "__name:=bad_simulator_%d" % (len(text) % 1000), "_world:=" + path],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=30, text=True)
        return p.returncode, p.stdout

    def test_8_bad_worlds_are_refused_with_file_line_problem(self):
        rc, out = self.run_bad_world('model( bitmap "rooms.png"\n size [20 0 1] )\nposition( pose [-5 0 0 0] )\n')
        self.assertNotEqual(rc, 0)
        self.assertIn("bad.world:2: zero or negative size", out)
        rc, out = self.run_bad_world('model( bitmap "rooms.png" size [20 12 1] )\n\nposition( pose [0 2 0 0] )\n')
        self.assertNotEqual(rc, 0)
        self.assertIn("bad.world:3: robot pose (0.000000, 2.000000) is inside an obstacle", out)
        rc, out = self.run_bad_world('model( bitmap "nothing.png" size [20 12 1] )\nposition( pose [-5 0 0 0] )\n')
        self.assertNotEqual(rc, 0)
        self.assertIn("bad.world:1: bitmap '", out)


if __name__ == "__main__":
    rostest.rosrun(PKG, "simulator_rostest", SimulatorTest)
