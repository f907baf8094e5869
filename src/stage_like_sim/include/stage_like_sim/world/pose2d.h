// Planar pose (x, y, yaw) and Stage's pose composition (pose_sum in Stage's stage.cc).
#pragma once

#include <cmath>

namespace stage_like_sim {

inline double normalizeAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

struct Pose2D {
  double x = 0.0, y = 0.0, yaw = 0.0;

  // `child` expressed in this pose's frame, returned in the parent frame.
  Pose2D compose(const Pose2D& child) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * child.x - s * child.y, y + s * child.x + c * child.y, normalizeAngle(yaw + child.yaw)};
  }
  // This pose expressed in `frame` (inverse of compose).
  Pose2D relativeTo(const Pose2D& frame) const {
    const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
    const double dx = x - frame.x, dy = y - frame.y;
    return {c * dx + s * dy, -s * dx + c * dy, normalizeAngle(yaw - frame.yaw)};
  }
};

struct Point2D {
  double x = 0.0, y = 0.0;
};

inline Point2D transformPoint(const Pose2D& p, const Point2D& q) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  return {p.x + c * q.x - s * q.y, p.y + s * q.x + c * q.y};
}

}  // namespace stage_like_sim
