#!/usr/bin/env python3
"""rostest node for test/grid_slam.test: grid_slam against the simulator's ground truth.

Runs scripts/evaluate_slam (it drives a coverage tour with ground truth and measures) and checks its
figures, then the /map contract (latched, frame map, 0/100/-1, resolution) and that an unchanged map is
not republished while the robot stands still.
"""
import json
import os
import subprocess
import sys
import tempfile
import time
import unittest

import rosgraph
import rospy
import rostest
import tf2_ros
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import LaserScan


class GridSlamAccuracy(unittest.TestCase):
    result = None

    @classmethod
    def setUpClass(cls):
        rospy.init_node('grid_slam_rostest')
        out = os.path.join(tempfile.mkdtemp(prefix='grid_slam_rostest_'), 'result.json')
        cmd = ['rosrun', 'stage_like_sim', 'evaluate_slam', '--out', out,
               '--max-mean-error', str(rospy.get_param('~max_mean_error')),
               '--max-max-error', str(rospy.get_param('~max_max_error')),
               '--min-aligned', str(rospy.get_param('~min_aligned')),
               '--duration', '600']
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                              timeout=120)
        cls.returncode, cls.stderr = proc.returncode, proc.stderr
        if os.path.exists(out):
            with open(out) as f:
                cls.result = json.load(f)
            sys.stdout.write(json.dumps(cls.result, indent=1) + '\n')

    def test_1_evaluation_passes_its_bounds(self):
        self.assertIsNotNone(self.result, 'evaluate_slam wrote no result: %s' % self.stderr[-2000:])
        self.assertEqual(self.returncode, 0, self.stderr[-2000:])

    def test_2_slam_beats_odometry_over_a_real_drive(self):
        r = self.result
        self.assertIsNotNone(r)
        self.assertGreater(r['distance_m'], 40.0, 'the tour must cover the building')
        self.assertGreater(r['pose_samples'], 100)
        self.assertLess(r['slam_position_error_m']['max'], r['odom_position_error_m']['max'])
        self.assertLess(r['slam_heading_error_rad']['max'], 0.1)

    def test_3_map_covers_and_matches_the_building(self):
        m = self.result['map']
        self.assertGreaterEqual(m['aligned_within_1_cell'], 0.95)
        self.assertEqual(m['occupied_outside_ground_truth'], 0)
        self.assertGreater(m['explored_reachable_pct'], 80.0)
        # The map grew from one scan to the whole ~19 x 12 m building.
        self.assertGreater(m['map_width'] * m['map_resolution'], 15.0)
        self.assertGreater(m['map_height'] * m['map_resolution'], 9.0)

    def test_4_keeps_up_with_30x_real_time(self):
        r = self.result
        self.assertGreater(r['achieved_real_time_factor'], 20.0)
        if r['slam_cpu_per_sim_s'] is not None:  # 1/30: one CPU second per 30 simulated seconds
            self.assertLess(r['slam_cpu_per_sim_s'], 1.0 / 30.0)

    def test_5_map_contract_and_no_republishing_when_still(self):
        maps = []
        sub = rospy.Subscriber('/map', OccupancyGrid, maps.append)
        # A latched message arrives when the connection is up: a wall-clock wait (5 simulated s are
        # 0.17 s of wall time at 30x, too short for a TCP handshake on a loaded machine).
        deadline = time.monotonic() + 10.0
        while not maps and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertTrue(maps, '/map is not latched')
        m = maps[0]
        self.assertEqual(m.header.frame_id, 'map')
        self.assertAlmostEqual(m.info.resolution, 0.1, places=5)
        self.assertEqual(len(m.data), m.info.width * m.info.height)
        self.assertTrue(set(m.data) <= {-1, 0, 100}, set(m.data))
        # The tour is over and the robot stands still: nothing new to integrate, nothing republished.
        rospy.sleep(5.0)
        sub.unregister()
        self.assertEqual(len(maps), 1, 'an unchanged map was republished')
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        t = buf.lookup_transform('map', 'odom', rospy.Time(0), rospy.Duration(5.0))
        self.assertEqual(t.header.frame_id, 'map')

    def test_6_survives_malformed_scans(self):
        pub = rospy.Publisher('/scan', LaserScan, queue_size=10)
        rospy.sleep(1.0)
        bad = [LaserScan(),  # no ranges, range_max 0
               LaserScan(angle_increment=float('nan'), range_max=10.0, ranges=[1.0] * 10),
               LaserScan(range_max=10.0, angle_increment=0.01, ranges=[float('nan'), -1.0, float('inf')] * 100)]
        bad[2].header.frame_id = 'no_such_frame'  # tf cannot place this laser
        for m in bad * 5:
            m.header.stamp = rospy.Time.now()
            pub.publish(m)
            rospy.sleep(0.05)
        rospy.sleep(1.0)
        pub.unregister()
        # Still registered and still serving tf and the map.
        rosgraph.Master('/grid_slam_rostest').lookupNode('/grid_slam')
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        self.assertTrue(buf.can_transform('map', 'odom', rospy.Time(0), rospy.Duration(5.0)))
        m = rospy.wait_for_message('/map', OccupancyGrid, timeout=10.0)
        self.assertGreater(m.info.width, 0)


if __name__ == '__main__':
    rostest.rosrun('stage_like_sim', 'grid_slam_accuracy', GridSlamAccuracy)
