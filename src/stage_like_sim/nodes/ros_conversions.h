// The one place where the package's nodes convert between ROS messages and the ROS-free libraries'
// types: yaw <-> quaternion (planar poses, REP 103: a rotation about z), Pose2D <-> Pose / Transform,
// and laser scans for the SLAM library (so grid_slam and slam_replay see the same input). Tested by
// nodes/test_ros_conversions.cpp without a master.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/laser_scan.h"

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

}  // namespace ros_conversions
