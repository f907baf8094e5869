#!/usr/bin/env python3
"""End-to-end rostest: stands between the navigator and the real exploration node. The first goal
it hands out lies inside a wall of the current map; the planner must abort it, the navigator must
count the failure and blacklist it, and the real exploration node must not choose it again."""
import collections
import math
import threading
import time
import unittest

import rospy
import rostest
from explore_msgs.msg import ExplorationStatus
from explore_msgs.srv import GetNextGoal, GetNextGoalResponse


def wall_point(grid, robot):
    """The occupied cell of the map farthest (in 4-steps) from any free cell, nearest the robot among
    those: a goal as deep inside a wall as the map allows, beyond the planner's goal tolerance."""
    w, h, r = grid.info.width, grid.info.height, grid.info.resolution
    ox, oy = grid.info.origin.position.x, grid.info.origin.position.y
    data = grid.data
    depth = [-1] * (w * h)
    queue = collections.deque(i for i, v in enumerate(data) if 0 <= v < 65)
    for i in queue:
        depth[i] = 0
    while queue:
        i = queue.popleft()
        x, y = i % w, i // w
        for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
            if 0 <= nx < w and 0 <= ny < h:
                j = ny * w + nx
                if depth[j] < 0 and data[j] >= 65:
                    depth[j] = depth[i] + 1
                    queue.append(j)
    best = None
    for i, d in enumerate(depth):
        if d <= 0:
            continue
        px, py = ox + (i % w + 0.5) * r, oy + (i // w + 0.5) * r
        key = (-d, math.hypot(px - robot.x, py - robot.y))
        if best is None or key < best[0]:
            best = (key, px, py)
    return best


class WallGoal(unittest.TestCase):
    def test_wall_goal_fails_once(self):
        rospy.init_node("e2e_wall_goal_check")
        real = rospy.ServiceProxy("/exploration_real/next_goal", GetNextGoal)
        rospy.wait_for_service("/exploration_real/next_goal", timeout=60)
        self.lock = threading.Lock()
        self.wall = None
        self.forwarded = []
        self.failures = []

        def on_request(req):
            with self.lock:
                if self.wall is None:
                    found = wall_point(req.map, req.robot_pose.pose.position)
                    if found is not None:
                        self.wall = found[1:]
                        res = GetNextGoalResponse(status=GetNextGoalResponse.GOAL, chosen_frontier_id=-1)
                        res.goal.header.frame_id = "map"
                        res.goal.pose.position.x, res.goal.pose.position.y = self.wall
                        res.goal.pose.orientation.w = 1.0
                        res.layout_latency_s = -1.0
                        rospy.loginfo("e2e_wall_goal_check: handing out a goal inside a wall at (%.2f, %.2f)",
                                      *self.wall)
                        return res
            res = real(req)
            with self.lock:
                self.forwarded.append((req, res))
            return res

        rospy.Service("/exploration/next_goal", GetNextGoal, on_request)
        statuses = []
        rospy.Subscriber("/exploration/status", ExplorationStatus, statuses.append)
        deadline = time.monotonic() + 150
        while time.monotonic() < deadline:
            with self.lock:
                n = len(self.forwarded)
            if (statuses and statuses[-1].termination) or n >= 4:
                break
            time.sleep(0.2)
        self.assertIsNotNone(self.wall, "never found a wall cell in the map")
        with self.lock:
            forwarded = list(self.forwarded)
        self.assertGreaterEqual(len(forwarded), 2, "the navigator did not ask again after the wall goal")
        self.assertGreaterEqual(statuses[-1].goals_failed, 1)
        for req, res in forwarded:
            self.assertTrue(any(math.hypot(p.x - self.wall[0], p.y - self.wall[1]) < 0.05 for p in req.blacklist),
                            "the wall goal is missing from the blacklist")
            if res.status == GetNextGoalResponse.GOAL:
                self.assertGreater(math.hypot(res.goal.pose.position.x - self.wall[0],
                                              res.goal.pose.position.y - self.wall[1]), 0.5)


if __name__ == "__main__":
    rostest.rosrun("partial_map", "e2e_wall_goal_check", WallGoal)
