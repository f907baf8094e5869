// Position and heading error of estimated poses against true ones (both in the map frame): mean and
// maximum, as slam_replay reports them (doc/grid_slam.md, "Offline replay").
#pragma once

#include <cstddef>
#include <string>

#include "stage_like_sim/geometry/pose2d.h"

namespace stage_like_sim {
namespace slam_evaluation {

struct PoseErrorStats {
  std::size_t n = 0;
  double sum = 0.0, max = 0.0, sum_yaw = 0.0, max_yaw = 0.0;  // m, rad

  void add(const Pose2D& estimate, const Pose2D& truth);
  // {"samples", "mean_m", "max_m", "mean_yaw_rad", "max_yaw_rad"}; zeros when empty.
  std::string json() const;
};

}  // namespace slam_evaluation
}  // namespace stage_like_sim
