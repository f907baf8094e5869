#include "stage_like_sim/planning/disc_footprint_check.h"

#include <algorithm>
#include <cmath>

#include "stage_like_sim/planning/costmap_inflation.h"

namespace stage_like_sim {
namespace planning {

namespace {
double pointToSegmentDistance(const Point2D& p, const Point2D& a, const Point2D& b) {
  const double vx = b.x - a.x, vy = b.y - a.y;
  const double len2 = vx * vx + vy * vy;
  double t = len2 > 0.0 ? ((p.x - a.x) * vx + (p.y - a.y) * vy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(a.x + t * vx - p.x, a.y + t * vy - p.y);
}

// Liang-Barsky: does segment [a, b] meet the closed box [x0, x1] x [y0, y1]?
bool segmentIntersectsBox(const Point2D& a, const Point2D& b, double x0, double y0, double x1, double y1) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - x0, x1 - a.x, a.y - y0, y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0.0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
  }
  return true;
}
}  // namespace

double segmentToCellDistance(const GridGeometry& g, const Point2D& a, const Point2D& b, int cx, int cy) {
  const double x0 = g.origin_x + cx * g.resolution, y0 = g.origin_y + cy * g.resolution;
  const double x1 = x0 + g.resolution, y1 = y0 + g.resolution;
  if (segmentIntersectsBox(a, b, x0, y0, x1, y1)) return 0.0;
  // Two disjoint convex polygons are closest at a vertex of one of them.
  double d = std::min(pointToCellDistance(g, a, cx, cy), pointToCellDistance(g, b, cx, cy));
  const Point2D corners[4] = {{x0, y0}, {x1, y0}, {x0, y1}, {x1, y1}};
  for (const Point2D& c : corners) d = std::min(d, pointToSegmentDistance(c, a, b));
  return d;
}

double segmentClearance(const Costmap& cm, const Point2D& a, const Point2D& b, double cap) {
  const GridGeometry& g = cm.geometry;
  int x0, y0, x1, y1;
  g.worldToCell(std::min(a.x, b.x) - cap, std::min(a.y, b.y) - cap, x0, y0);
  g.worldToCell(std::max(a.x, b.x) + cap, std::max(a.y, b.y) + cap, x1, y1);
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, g.width - 1);
  y1 = std::min(y1, g.height - 1);
  double best = cap;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      if (!cm.occupied[g.index(x, y)]) continue;
      best = std::min(best, segmentToCellDistance(g, a, b, x, y));
      if (best <= 0.0) return 0.0;
    }
  return best;
}

double trajectoryClearance(const Costmap& cm, const std::vector<Pose2D>& poses, double cap) {
  if (poses.empty()) return cap;
  if (poses.size() == 1) return segmentClearance(cm, {poses[0].x, poses[0].y}, {poses[0].x, poses[0].y}, cap);
  double best = cap;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const Point2D a{poses[i - 1].x, poses[i - 1].y}, b{poses[i].x, poses[i].y};
    // Sagitta of a circular arc of chord length L turning by dtheta: (L / 2) tan(|dtheta| / 4).
    const double chord = std::hypot(b.x - a.x, b.y - a.y);
    const double dtheta = std::abs(normalizeAngle(poses[i].yaw - poses[i - 1].yaw));
    const double sagitta = 0.5 * chord * std::tan(std::min(dtheta, M_PI) / 4.0);
    best = std::min(best, segmentClearance(cm, a, b, cap) - sagitta);
  }
  return best;
}

bool trajectoryCollides(const Costmap& cm, const std::vector<Pose2D>& poses, double radius) {
  if (poses.size() == 1) return discCollides(cm, {poses[0].x, poses[0].y}, radius);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const Point2D a{poses[i - 1].x, poses[i - 1].y}, b{poses[i].x, poses[i].y};
    const double chord = std::hypot(b.x - a.x, b.y - a.y);
    const double dtheta = std::abs(normalizeAngle(poses[i].yaw - poses[i - 1].yaw));
    const double reach = radius + 0.5 * chord * std::tan(std::min(dtheta, M_PI) / 4.0);
    // Clearance is capped at reach + 1 mm, so "<= reach" means an occupied cell within reach.
    if (segmentClearance(cm, a, b, reach + 1e-3) <= reach) return true;
  }
  return false;
}

bool discCollides(const Costmap& cm, const Point2D& p, double radius) {
  return segmentClearance(cm, p, p, radius + cm.geometry.resolution) < radius;
}

}  // namespace planning
}  // namespace stage_like_sim
