#include "stage_like_sim/slam/motion_gate.h"

#include <cmath>

namespace stage_like_sim {
namespace slam {

MotionGate::MotionGate(double linear_update, double angular_update, double temporal_update)
    : linear_update_(linear_update), angular_update_(angular_update), temporal_update_(temporal_update) {}

bool MotionGate::shouldProcess(const Pose2D& odom, double stamp) {
  if (have_last_) {
    linear_ += std::hypot(odom.x - last_odom_.x, odom.y - last_odom_.y);
    angular_ += std::abs(normalizeAngle(odom.yaw - last_odom_.yaw));
  }
  last_odom_ = odom;
  have_last_ = true;
  if (first_) return true;
  if (linear_ >= linear_update_ || angular_ >= angular_update_) return true;
  return temporal_update_ > 0.0 && stamp - last_processed_stamp_ >= temporal_update_;
}

void MotionGate::markProcessed(double stamp) {
  first_ = false;
  linear_ = 0.0;
  angular_ = 0.0;
  last_processed_stamp_ = stamp;
}

}  // namespace slam
}  // namespace stage_like_sim
