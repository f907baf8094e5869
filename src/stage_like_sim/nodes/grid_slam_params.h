// The grid_slam node's ~parameters (doc/grid_slam.md), read into the library's parameter structs.
// Shared by the grid_slam node and slam_replay, so a replay runs the SLAM the node would.
#pragma once

#include <string>

#include <ros/console.h>
#include <ros/node_handle.h>

#include "stage_like_sim/slam/grid_slam.h"
#include "stage_like_sim/slam/occupancy_export.h"

namespace grid_slam_params {

// ~name, or `fallback` (with a warning) unless it is > 0.
template <typename T>
T positiveParam(ros::NodeHandle& pnh, const std::string& name, T fallback) {
  T value = pnh.param<T>(name, fallback);
  if (!(value > T(0))) {
    ROS_WARN("grid_slam: ~%s must be > 0, using %g", name.c_str(), static_cast<double>(fallback));
    value = fallback;
  }
  return value;
}

// ~name, or `fallback` (with a warning) unless it is in (lo, hi).
double probabilityParam(ros::NodeHandle& pnh, const std::string& name, double fallback, double lo, double hi);

// Out-of-range values are logged and replaced by the default.
stage_like_sim::slam::GridSlamParams readSlamParams(ros::NodeHandle& pnh);
stage_like_sim::slam::ExportParams readExportParams(ros::NodeHandle& pnh);

}  // namespace grid_slam_params
