// Stuck detection, like move_base's oscillation_timeout / oscillation_distance: the robot must move
// (or turn) by a minimum amount within a timeout, otherwise the goal is given up.
#pragma once

#include "stage_like_sim/planning/occupancy_grid.h"

namespace stage_like_sim {
namespace planning {

struct ProgressParams {
  double timeout = 20.0;   // s without progress before giving up (0 disables)
  double distance = 0.2;   // m the robot must move to count as progress
  double angle = 0.8;      // rad the robot may turn instead, while turning to the goal heading
};

class ProgressMonitor {
 public:
  explicit ProgressMonitor(ProgressParams params = ProgressParams()) : params_(params) {}

  void reset(const Pose2D& pose, double now);
  // Returns false once the robot has not progressed for the timeout. Turning counts only when
  // count_turning is set (the final turn to the goal heading): a robot spinning on the spot while
  // trying to follow a path is not getting anywhere.
  bool update(const Pose2D& pose, double now, bool count_turning = false);
  double secondsWithoutProgress(double now) const { return now - since_; }
  const ProgressParams& params() const { return params_; }

 private:
  ProgressParams params_;
  Pose2D reference_;
  double since_ = 0.0;
};

}  // namespace planning
}  // namespace stage_like_sim
