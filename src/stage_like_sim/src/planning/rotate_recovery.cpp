#include "stage_like_sim/planning/rotate_recovery.h"

#include <cmath>

namespace stage_like_sim {
namespace planning {

void RotateRecovery::start(const Pose2D& pose, double now) {
  active_ = true;
  turned_ = 0.0;
  last_yaw_ = pose.yaw;
  started_ = now;
}

VelocityCommand RotateRecovery::step(const Pose2D& pose) {
  VelocityCommand cmd;
  if (!active_) return cmd;
  turned_ += std::abs(normalizeAngle(pose.yaw - last_yaw_));
  last_yaw_ = pose.yaw;
  if (turned_ >= 2.0 * M_PI) {
    active_ = false;
    return cmd;
  }
  cmd.w = speed_;
  return cmd;
}

}  // namespace planning
}  // namespace stage_like_sim
