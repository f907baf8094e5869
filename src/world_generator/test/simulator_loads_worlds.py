#!/usr/bin/env python3
"""rostest: every bundled world loads in the stage_like_sim simulator.

For each world folder under ~worlds_dir, start `simulator` on its .world file (one at a
time, as fast as possible), then check what the simulator reports against our files:
- /simulator/ground_truth answers; its start pose is the world's start pose; its reachable
  area (free space the 0.2 m robot can sweep) is within 3 % of our free area;
- /scan arrives with 541 beams over 270 degrees, every beam longer than the robot radius
  (the robot is not stuck in a wall);
- the simulator is still running (it refused nothing).
"""
import json
import math
import os
import subprocess
import tempfile
import threading
import time
import unittest

import rospy
import rostest
from explore_msgs.srv import GetGroundTruth
from sensor_msgs.msg import LaserScan

PKG = "world_generator"


class SimulatorLoadsWorlds(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("simulator_loads_worlds")
        cls.worlds_dir = rospy.get_param("~worlds_dir")
        cls.lock = threading.Lock()
        cls.scans = []
        rospy.Subscriber("/scan", LaserScan, cls.on_scan, queue_size=5)

    @classmethod
    def on_scan(cls, msg):
        with cls.lock:
            cls.scans.append(msg)

    def run_world(self, name):
        folder = os.path.join(self.worlds_dir, name)
        with open(os.path.join(folder, name + "_rooms.json")) as f:
            doc = json.load(f)
        with self.lock:
            self.scans.clear()
        # stderr to a file, not a pipe: a chatty simulator must never block on a full pipe.
        errors = tempfile.TemporaryFile()
        proc = subprocess.Popen(["rosrun", "stage_like_sim", "simulator", "__name:=simulator",
                                 "_world:=" + os.path.join(folder, name + ".world"), "_real_time_factor:=0"],
                                stdout=subprocess.DEVNULL, stderr=errors)
        try:
            deadline = time.time() + 60.0
            while True:
                if proc.poll() is not None:
                    errors.seek(0)
                    self.fail("%s: the simulator refused the world (exit %d): %s" % (
                        name, proc.returncode, errors.read().decode(errors="replace")[-600:]))
                try:
                    rospy.wait_for_service("/simulator/ground_truth", timeout=0.5)
                    break
                except rospy.ROSException:
                    self.assertLess(time.time(), deadline, "%s: no /simulator/ground_truth within 60 s" % name)
            gt = rospy.ServiceProxy("/simulator/ground_truth", GetGroundTruth)()
            x, y, yaw = doc["start_pose"]
            self.assertAlmostEqual(gt.start_pose.position.x, x, delta=0.01, msg=name)
            self.assertAlmostEqual(gt.start_pose.position.y, y, delta=0.01, msg=name)
            q = gt.start_pose.orientation
            sim_yaw = 2.0 * math.atan2(q.z, q.w)
            self.assertAlmostEqual(math.remainder(sim_yaw - yaw, 2 * math.pi), 0.0, delta=0.01, msg=name)
            free = doc["free_area_m2"]
            rospy.loginfo("%s: simulator reachable area %.1f m2, world free area %.1f m2",
                          name, gt.reachable_area_m2, free)
            self.assertLess(abs(gt.reachable_area_m2 - free), 0.03 * free,
                            "%s: simulator reachable area %.1f m2, world free area %.1f m2"
                            % (name, gt.reachable_area_m2, free))
            deadline = time.time() + 30.0
            scan = None
            while time.time() < deadline and scan is None:
                with self.lock:
                    scan = self.scans[-1] if self.scans else None
                time.sleep(0.05)
            self.assertIsNotNone(scan, "%s: no /scan within 30 s" % name)
            self.assertEqual(len(scan.ranges), 541, name)
            self.assertAlmostEqual(scan.angle_max - scan.angle_min, math.radians(270.0), delta=0.01, msg=name)
            self.assertGreater(min(scan.ranges), 0.2, name)
            self.assertIsNone(proc.poll(), "%s: the simulator exited" % name)
        finally:
            proc.terminate()
            try:
                proc.wait(timeout=15.0)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
            errors.close()
            # The next simulator must not find this one's service still registered.
            deadline = time.time() + 15.0
            while time.time() < deadline:
                try:
                    rospy.wait_for_service("/simulator/ground_truth", timeout=0.2)
                except rospy.ROSException:
                    break
                time.sleep(0.2)

    def test_every_bundled_world(self):
        names = sorted(n for n in os.listdir(self.worlds_dir)
                       if os.path.isfile(os.path.join(self.worlds_dir, n, n + ".world")))
        self.assertGreaterEqual(len(names), 12)
        for name in names:
            t0 = time.time()
            self.run_world(name)
            rospy.loginfo("%s loads in the simulator (%.1f s)", name, time.time() - t0)


if __name__ == "__main__":
    rostest.rosrun(PKG, "simulator_loads_worlds", SimulatorLoadsWorlds)
