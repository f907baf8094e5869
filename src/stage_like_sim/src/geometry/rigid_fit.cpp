#include "stage_like_sim/geometry/rigid_fit.h"

#include <algorithm>
#include <cmath>

namespace stage_like_sim {

RigidFit fitRigidTransform(const std::vector<Point2D>& from, const std::vector<Point2D>& to) {
  RigidFit fit;
  const std::size_t n = from.size();
  if (n < 2 || to.size() != n) return fit;
  double fx = 0.0, fy = 0.0, tx = 0.0, ty = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    fx += from[i].x;
    fy += from[i].y;
    tx += to[i].x;
    ty += to[i].y;
  }
  fx /= n;
  fy /= n;
  tx /= n;
  ty /= n;
  // In 2-D the optimal rotation is the angle of sum(conj(a_i) * b_i) over the centred points.
  double dot = 0.0, cross = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = from[i].x - fx, ay = from[i].y - fy, bx = to[i].x - tx, by = to[i].y - ty;
    dot += ax * bx + ay * by;
    cross += ax * by - ay * bx;
  }
  const double yaw = (dot == 0.0 && cross == 0.0) ? 0.0 : std::atan2(cross, dot);
  const double c = std::cos(yaw), s = std::sin(yaw);
  fit.transform = Pose2D{tx - (c * fx - s * fy), ty - (s * fx + c * fy), yaw};
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2D p = transformPoint(fit.transform, from[i]);
    const double d = std::hypot(p.x - to[i].x, p.y - to[i].y);
    sum += d;
    fit.residual_max = std::max(fit.residual_max, d);
  }
  fit.residual_mean = sum / n;
  fit.valid = true;
  return fit;
}

}  // namespace stage_like_sim
