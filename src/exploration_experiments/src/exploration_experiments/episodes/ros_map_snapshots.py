"""Node map_snapshots (`rosrun exploration_experiments map_snapshots`), the ROS side of map_snapshots.py:
saves /map as PGM + YAML when /exploration/status's explored % crosses ~thresholds (default
20,40,60,80,90,95), into ~out_dir, and keeps ~progress_file (if set) holding the
latest status as JSON. Started by the experiment runner inside each episode's ROS graph: the maps feed
the report's layout snapshots (thesis Figs 6.38/6.39), the progress file its live line and stall watchdog."""
import json
import os

import rospy
from explore_msgs.msg import ExplorationStatus
from nav_msgs.msg import OccupancyGrid

from exploration_experiments.episodes.map_snapshots import SNAPSHOT_PCTS, SnapshotSchedule, snapshot_name, write_map


def main():
    rospy.init_node("map_snapshots")
    out_dir = rospy.get_param("~out_dir")
    thresholds = [float(t) for t in str(rospy.get_param("~thresholds", ",".join(map(str, SNAPSHOT_PCTS))))
                  .split(",") if t.strip()]
    progress_file = rospy.get_param("~progress_file", "")
    schedule = SnapshotSchedule(thresholds)
    latest = {}

    def on_map(grid):
        latest["map"] = grid

    def on_status(status):
        if progress_file:
            tmp = progress_file + ".tmp"
            with open(tmp, "w") as handle:
                json.dump({"sim_time_s": status.header.stamp.to_sec(), "explored_pct": status.explored_pct,
                           "distance_m": status.distance_m, "goals_selected": status.goals_selected,
                           "goals_failed": status.goals_failed, "state": status.state}, handle)
            os.replace(tmp, progress_file)
        grid = latest.get("map")
        if grid is None:
            return
        for threshold in schedule.crossed(status.explored_pct):
            info = grid.info
            try:
                write_map(out_dir, snapshot_name(threshold), info.width, info.height, info.resolution,
                          (info.origin.position.x, info.origin.position.y), grid.data)
                rospy.loginfo("map_snapshots: %.0f %% explored -> %s", threshold, snapshot_name(threshold))
            except (OSError, ValueError) as error:
                rospy.logwarn("map_snapshots: cannot save the %.0f %% map: %s", threshold, error)

    rospy.Subscriber("/map", OccupancyGrid, on_map, queue_size=1)
    rospy.Subscriber("/exploration/status", ExplorationStatus, on_status, queue_size=10)
    rospy.spin()

