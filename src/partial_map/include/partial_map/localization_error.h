// SLAM pose error against ground truth over a run ("after a full exploration of the
// largest world, measure the robot pose error"), so every episode of an experiment measures the
// localization it explored with. The map and odom frames start at the robot's start pose, so a
// world-frame ground-truth pose p_w is start^-1 * p_w in the map frame.
#pragma once
#include <cstddef>
#include <optional>

#include "partial_map/grid_map.h"

namespace partial_map {

// start^-1 * world_pose: a world-frame pose expressed in the frame that starts at `start`.
Pose2 worldToStartFrame(const Pose2& start, const Pose2& world_pose);

struct LocalizationErrorSummary {
  std::size_t samples = 0;
  double mean_m = 0, rms_m = 0, max_m = 0, final_m = 0;
  double max_yaw_rad = 0;
};

class LocalizationErrorStats {
 public:
  // Both poses in the map frame.
  void add(const Pose2& truth, const Pose2& estimate);
  std::optional<LocalizationErrorSummary> summary() const;

 private:
  std::size_t n_ = 0;
  double sum_ = 0, sum_sq_ = 0, max_ = 0, last_ = 0, max_yaw_ = 0;
};

}  // namespace partial_map
