#include "stage_like_sim/planning/progress_monitor.h"

#include <cmath>

namespace stage_like_sim {
namespace planning {

void ProgressMonitor::reset(const Pose2D& pose, double now) {
  reference_ = pose;
  since_ = now;
}

bool ProgressMonitor::update(const Pose2D& pose, double now, bool count_turning) {
  const bool moved = std::hypot(pose.x - reference_.x, pose.y - reference_.y) >= params_.distance;
  const bool turned = count_turning && std::abs(normalizeAngle(pose.yaw - reference_.yaw)) >= params_.angle;
  if (moved || turned || now < since_) {  // time going backwards (bag loop, sim reset): restart
    reset(pose, now);
    return true;
  }
  return params_.timeout <= 0.0 || now - since_ < params_.timeout;
}

}  // namespace planning
}  // namespace stage_like_sim
