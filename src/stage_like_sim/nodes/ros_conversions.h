// The one place where the package's nodes convert between ROS messages and the ROS-free libraries'
// types: yaw <-> quaternion (planar poses, REP 103: a rotation about z), Pose2D <-> Pose / Transform,
// laser scans for the SLAM library (so grid_slam and slam_replay see the same input), and occupancy grids
// for the map evaluation. Tested by
// nodes/test_ros_conversions.cpp without a master.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/laser_scan.h"
#include "stage_like_sim/slam/occupancy_export.h"

#include <cmath>
#include <string>

namespace ros_conversions {

// The heading of a quaternion (tf2::getYaw: the yaw of its roll-pitch-yaw decomposition).
inline double yawOf(const geometry_msgs::Quaternion& q) { return tf2::getYaw(q); }

// The rotation by `yaw` about z.
inline geometry_msgs::Quaternion quaternionOfYaw(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  geometry_msgs::Quaternion m;
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  m.w = q.w();
  return m;
}

inline stage_like_sim::Pose2D pose2DOf(const geometry_msgs::Pose& p) {
  return stage_like_sim::Pose2D{p.position.x, p.position.y, yawOf(p.orientation)};
}

inline stage_like_sim::Pose2D pose2DOf(const geometry_msgs::Transform& t) {
  return stage_like_sim::Pose2D{t.translation.x, t.translation.y, yawOf(t.rotation)};
}

inline geometry_msgs::Pose poseMsg(const stage_like_sim::Pose2D& p) {
  geometry_msgs::Pose m;
  m.position.x = p.x;
  m.position.y = p.y;
  m.orientation = quaternionOfYaw(p.yaw);
  return m;
}

inline geometry_msgs::Transform transformMsg(const stage_like_sim::Pose2D& p) {
  geometry_msgs::Transform m;
  m.translation.x = p.x;
  m.translation.y = p.y;
  m.rotation = quaternionOfYaw(p.yaw);
  return m;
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

// A map message as the evaluation library's grid; false with the reason for a rotated origin (the
// library places cells by an axis-aligned origin) or a data size that does not match the dimensions.
inline bool occupancyGridDataOf(const nav_msgs::OccupancyGrid& msg, stage_like_sim::slam::OccupancyGridData* out,
                                std::string* error) {
  if (std::abs(yawOf(msg.info.origin.orientation)) > 1e-6) {
    *error = "the map's origin is rotated";
    return false;
  }
  if (msg.data.size() != static_cast<std::size_t>(msg.info.width) * msg.info.height) {
    *error = "the map has " + std::to_string(msg.data.size()) + " cells for " + std::to_string(msg.info.width) +
             " x " + std::to_string(msg.info.height);
    return false;
  }
  out->width = static_cast<int>(msg.info.width);
  out->height = static_cast<int>(msg.info.height);
  out->resolution = msg.info.resolution;
  out->origin_x = msg.info.origin.position.x;
  out->origin_y = msg.info.origin.position.y;
  out->data = msg.data;
  return true;
}

}  // namespace ros_conversions
