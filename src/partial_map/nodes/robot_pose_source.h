// The robot's pose in the map frame from tf (grid_slam's map -> odom and the simulator's odometry).
// In lockstep (doc/interfaces.md) it is the pose at the step exactly, waited for up to a wall-clock limit.
#pragma once
#include <optional>
#include <string>

#include <geometry_msgs/PoseStamped.h>
#include <tf2_ros/transform_listener.h>

#include "partial_map/grid_map.h"

namespace partial_map {

class RobotPoseSource {
 public:
  RobotPoseSource(std::string map_frame, std::string robot_frame, bool lockstep, double wait_s)
      : listener_(buffer_), map_frame_(std::move(map_frame)), robot_frame_(std::move(robot_frame)),
        lockstep_(lockstep), wait_s_(wait_s) {}
  // `step`: the lockstep step's stamp (ignored when free-running: the newest transform).
  bool pose(const ros::Time& step, geometry_msgs::PoseStamped* pose);
  std::optional<Point2> position(const ros::Time& step);
  const tf2_ros::Buffer& buffer() const { return buffer_; }

 private:
  tf2_ros::Buffer buffer_;
  tf2_ros::TransformListener listener_;
  std::string map_frame_, robot_frame_;
  bool lockstep_;
  double wait_s_;
};

}  // namespace partial_map
