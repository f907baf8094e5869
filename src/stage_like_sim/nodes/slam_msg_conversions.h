// Conversions between ROS messages and the SLAM library's types, shared by the grid_slam node and
// slam_replay (so the live and the replayed SLAM see the same input).
#pragma once

#include <geometry_msgs/Transform.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/utils.h>

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/laser_scan.h"

namespace slam_msg_conversions {

inline stage_like_sim::Pose2D poseFromTransform(const geometry_msgs::Transform& t) {
  return stage_like_sim::Pose2D{t.translation.x, t.translation.y, tf2::getYaw(t.rotation)};
}

inline stage_like_sim::slam::LaserScan2D laserScanFromMsg(const sensor_msgs::LaserScan& msg) {
  stage_like_sim::slam::LaserScan2D scan;
  scan.angle_min = msg.angle_min;
  scan.angle_increment = msg.angle_increment;
  scan.range_min = msg.range_min;
  scan.range_max = msg.range_max;
  scan.ranges = msg.ranges;
  return scan;
}

}  // namespace slam_msg_conversions
