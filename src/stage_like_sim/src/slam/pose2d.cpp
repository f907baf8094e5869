#include "stage_like_sim/slam/pose2d.h"

#include <cmath>

namespace stage_like_sim {
namespace slam {

double normalizeAngle(double angle) {
  double a = std::remainder(angle, 2.0 * M_PI);  // in [-pi, pi]
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

Pose2D compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return Pose2D{a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, normalizeAngle(a.theta + b.theta)};
}

Pose2D inverse(const Pose2D& p) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return Pose2D{-c * p.x - s * p.y, s * p.x - c * p.y, normalizeAngle(-p.theta)};
}

Pose2D between(const Pose2D& from, const Pose2D& to) { return compose(inverse(from), to); }

void transformPoint(const Pose2D& p, double x, double y, double* out_x, double* out_y) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  *out_x = p.x + c * x - s * y;
  *out_y = p.y + s * x + c * y;
}

}  // namespace slam
}  // namespace stage_like_sim
