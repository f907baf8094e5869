#include "stage_like_sim/slam_evaluation/pose_error_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stage_like_sim {
namespace slam_evaluation {

void PoseErrorStats::add(const Pose2D& estimate, const Pose2D& truth) {
  const double e = std::hypot(estimate.x - truth.x, estimate.y - truth.y);
  const double ey = std::fabs(normalizeAngle(estimate.yaw - truth.yaw));
  ++n;
  sum += e;
  sum_yaw += ey;
  max = std::max(max, e);
  max_yaw = std::max(max_yaw, ey);
}

std::string PoseErrorStats::json() const {
  char buf[256];
  std::snprintf(buf, sizeof(buf), "{\"samples\": %zu, \"mean_m\": %.4f, \"max_m\": %.4f, \"mean_yaw_rad\": %.5f, "
                "\"max_yaw_rad\": %.5f}", n, n ? sum / n : 0.0, max, n ? sum_yaw / n : 0.0, max_yaw);
  return buf;
}

}  // namespace slam_evaluation
}  // namespace stage_like_sim
