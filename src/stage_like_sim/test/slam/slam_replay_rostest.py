#!/usr/bin/env python3
"""rostest node for test/slam_replay.test: grid_slam replayed offline from a bag recorded here.

While scripts/evaluate_slam drives a ground-truth tour and measures the live grid_slam, this node writes
/scan, /tf, /tf_static and /base_pose_ground_truth into a bag. slam_replay then runs the same SLAM over
the bag: its pose error and wall alignment must be as good as the live run's bounds, and two replays
must agree exactly (loop closure runs inline, so the replay is deterministic).
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import threading
import unittest

import rosbag
import rospy
import rostest
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage


def replay(bag, world, out_dir, name, *params):
    out = os.path.join(out_dir, name + '.json')
    cmd = ['rosrun', 'stage_like_sim', 'slam_replay', '__name:=replay_' + name, '_bag:=' + bag, '_world:=' + world,
           '_output:=' + out, '_map_output:=' + os.path.join(out_dir, name)] + list(params)
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=120)
    result = None
    if os.path.exists(out):
        with open(out) as f:
            result = json.load(f)
    return proc, result


class SlamReplay(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('slam_replay_rostest')
        cls.world = rospy.get_param('~world')
        cls.dir = tempfile.mkdtemp(prefix='slam_replay_rostest_')
        cls.bag_path = os.path.join(cls.dir, 'tour.bag')
        bag = rosbag.Bag(cls.bag_path, 'w')
        lock = threading.Lock()

        def writer(topic):
            def write(msg):
                with lock:
                    if bag is not None:
                        stamp = msg.transforms[0].header.stamp if topic.startswith('/tf') else msg.header.stamp
                        # A bag cannot index time 0 (the static laser mounting is stamped 0).
                        bag.write(topic, msg, max(stamp, rospy.Time(0, 1)))
            return write
        subs = [rospy.Subscriber('/scan', LaserScan, writer('/scan'), queue_size=100),
                rospy.Subscriber('/tf', TFMessage, writer('/tf'), queue_size=1000),
                rospy.Subscriber('/tf_static', TFMessage, writer('/tf_static'), queue_size=10),
                rospy.Subscriber('/base_pose_ground_truth', Odometry, writer('/base_pose_ground_truth'),
                                 queue_size=100)]
        live = os.path.join(cls.dir, 'live.json')
        # A shortened tour keeps the test short; the SLAM still sees most of the building.
        proc = subprocess.run(['rosrun', 'stage_like_sim', 'evaluate_slam', '--out', live, '--duration', '240',
                               '--max-waypoints', '12'],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=150)
        for s in subs:
            s.unregister()
        with lock:
            bag.close()
            bag = None
        cls.live = None
        if os.path.exists(live):
            with open(live) as f:
                cls.live = json.load(f)
        cls.live_stderr = proc.stderr
        cls.proc, cls.result = replay(cls.bag_path, cls.world, cls.dir, 'first')
        sys.stdout.write(json.dumps({'live': cls.live, 'replay': cls.result}, indent=1) + '\n')

    def test_1_replay_measures_the_recorded_run(self):
        self.assertIsNotNone(self.live, self.live_stderr[-2000:])
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr[-2000:])
        r = self.result
        self.assertIsNotNone(r)
        self.assertGreater(r['scans'], 200)
        # Only at the ends of the recording, where a scan is outside the recorded tf span.
        self.assertLess(r['scans_without_odometry'], 0.01 * r['scans'])
        self.assertGreater(r['processed'], 50)
        self.assertGreater(r['pose_error_online']['samples'], 50)
        # The same SLAM on the same data: as accurate as grid_slam.test requires of the live node.
        self.assertLess(r['pose_error_online']['mean_m'], 0.10)
        self.assertLess(r['pose_error_online']['max_m'], 0.25)
        self.assertLess(r['pose_error_online']['max_m'], r['odometry_error']['max_m'])
        self.assertGreaterEqual(r['map_alignment']['within_1_cell'], 0.95)
        self.assertGreater(r['map_alignment']['occupied_cells'], 500)
        self.assertIsNotNone(r['pose_error_final_trajectory'])
        fit = r['final_trajectory_affine_fit']  # a consistent map of a small building: scale ~1, small residual
        self.assertAlmostEqual(fit['scale_max'], 1.0, delta=0.01)
        self.assertAlmostEqual(fit['scale_min'], 1.0, delta=0.01)
        self.assertLessEqual(fit['residual_mean_m'], r['pose_error_final_trajectory']['mean_m'] + 1e-4)
        # The rigid fit takes out only the whole map's rotation and offset: on a small building they are
        # small, and the map placed by it is at least as consistent with the true walls.
        rigid = r['final_trajectory_rigid_fit']
        self.assertLess(abs(rigid['yaw_rad']), 0.02)
        self.assertLess(math.hypot(rigid['x_m'], rigid['y_m']), 0.2)
        self.assertLessEqual(rigid['residual_mean_m'], r['pose_error_final_trajectory']['mean_m'] + 0.01)
        after = r['map_alignment_after_rigid_fit']
        self.assertEqual(after['occupied_cells'], r['map_alignment']['occupied_cells'])
        self.assertGreaterEqual(after['within_1_cell'], 0.95)
        self.assertGreater(r['loop_closure']['keyframes'], 50)
        with open(os.path.join(self.dir, 'first.yaml')) as f:
            self.assertIn('image: first.pgm', f.read())
        with open(os.path.join(self.dir, 'first.pgm'), 'rb') as f:
            self.assertTrue(f.read(2) == b'P5')

    def test_2_replay_is_deterministic(self):
        proc, again = replay(self.bag_path, self.world, self.dir, 'again')
        self.assertEqual(proc.returncode, 0, proc.stderr[-2000:])
        for key in ('processed', 'matched', 'pose_error_online', 'pose_error_final_trajectory', 'map_alignment',
                    'loop_closure', 'final_trajectory_affine_fit', 'final_trajectory_rigid_fit',
                    'map_alignment_after_rigid_fit'):
            self.assertEqual(again[key], self.result[key], key)

    def test_3_parameters_reach_the_slam(self):
        proc, plain = replay(self.bag_path, self.world, self.dir, 'plain', '_loop_closure:=false',
                             '_linear_update:=0.5', '_angular_update:=0.5')
        self.assertEqual(proc.returncode, 0, proc.stderr[-2000:])
        self.assertNotIn('loop_closure', plain)
        self.assertLess(plain['processed'], self.result['processed'])

    def test_4_clear_errors_for_bad_input(self):
        missing = subprocess.run(['rosrun', 'stage_like_sim', 'slam_replay', '__name:=replay_missing',
                                  '_bag:=' + os.path.join(self.dir, 'no_such.bag')],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=30)
        self.assertEqual(missing.returncode, 2)
        self.assertIn('cannot open', missing.stderr + missing.stdout)
        empty_path = os.path.join(self.dir, 'no_scans.bag')
        with rosbag.Bag(empty_path, 'w') as bag:
            bag.write('/base_pose_ground_truth', Odometry(), rospy.Time(1))
        empty = subprocess.run(['rosrun', 'stage_like_sim', 'slam_replay', '__name:=replay_empty', '_bag:=' + empty_path],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=30)
        self.assertEqual(empty.returncode, 1, empty.stderr)
        self.assertEqual(json.loads(empty.stdout)['scans'], 0)
        garbage_path = os.path.join(self.dir, 'garbage.bag')
        with open(garbage_path, 'wb') as f:
            f.write(b'#ROSBAG V2.0\n' + os.urandom(4096))
        garbage = subprocess.run(['rosrun', 'stage_like_sim', 'slam_replay', '__name:=replay_garbage',
                                  '_bag:=' + garbage_path],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=30)
        self.assertEqual(garbage.returncode, 2, garbage.stdout + garbage.stderr)
        self.assertIn('slam_replay: cannot', garbage.stderr + garbage.stdout)
        world = subprocess.run(['rosrun', 'stage_like_sim', 'slam_replay', '__name:=replay_world', '_bag:=' + empty_path,
                                '_world:=' + os.path.join(self.dir, 'no_such.world')],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=30)
        self.assertEqual(world.returncode, 2)
        self.assertIn('cannot load ~world', world.stderr + world.stdout)


if __name__ == '__main__':
    rostest.rosrun('stage_like_sim', 'slam_replay', SlamReplay)
