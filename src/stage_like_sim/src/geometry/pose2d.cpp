#include "stage_like_sim/geometry/pose2d.h"

#include <cmath>

namespace stage_like_sim {

double normalizeAngle(double angle) {
  double a = std::remainder(angle, 2.0 * M_PI);  // in [-pi, pi]
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

Pose2D compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return Pose2D{a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, normalizeAngle(a.yaw + b.yaw)};
}

Pose2D inverse(const Pose2D& p) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  return Pose2D{-c * p.x - s * p.y, s * p.x - c * p.y, normalizeAngle(-p.yaw)};
}

// Rotates the difference directly instead of composing with inverse(from): fewer roundings.
Pose2D between(const Pose2D& from, const Pose2D& to) {
  const double c = std::cos(from.yaw), s = std::sin(from.yaw);
  const double dx = to.x - from.x, dy = to.y - from.y;
  return Pose2D{c * dx + s * dy, -s * dx + c * dy, normalizeAngle(to.yaw - from.yaw)};
}

Point2D transformPoint(const Pose2D& p, const Point2D& q) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  return Point2D{p.x + c * q.x - s * q.y, p.y + s * q.x + c * q.y};
}

}  // namespace stage_like_sim
