#include "synthetic_world.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stage_like_sim {
namespace slam {
namespace testing {

void SyntheticWorld::addBox(double xmin, double ymin, double xmax, double ymax) {
  addSegment(xmin, ymin, xmax, ymin);
  addSegment(xmax, ymin, xmax, ymax);
  addSegment(xmax, ymax, xmin, ymax);
  addSegment(xmin, ymax, xmin, ymin);
}

double SyntheticWorld::castRay(double x, double y, double angle, double max_range) const {
  const double dx = std::cos(angle), dy = std::sin(angle);
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments_) {
    const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
    const double denom = dx * ey - dy * ex;
    if (std::abs(denom) < 1e-12) continue;
    const double wx = s.x0 - x, wy = s.y0 - y;
    const double t = (wx * ey - wy * ex) / denom;  // along the ray
    const double u = (wx * dy - wy * dx) / denom;  // along the segment
    if (t > 1e-9 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
  }
  return best <= max_range ? best : std::numeric_limits<double>::infinity();
}

LaserScan2D SyntheticWorld::scan(const Pose2D& laser_pose, const LaserConfig& config, std::mt19937* rng) const {
  LaserScan2D scan;
  scan.angle_min = -config.fov / 2.0;
  scan.angle_increment = config.fov / (config.beams - 1);
  scan.range_min = 0.0;
  scan.range_max = config.range_max;
  std::normal_distribution<double> noise(0.0, config.sigma);
  for (int i = 0; i < config.beams; ++i) {
    const double a = laser_pose.yaw + scan.angle_min + i * scan.angle_increment;
    double r = castRay(laser_pose.x, laser_pose.y, a, config.range_max);
    if (std::isinf(r)) r = config.range_max;
    else if (rng && config.sigma > 0.0) r = std::min(config.range_max - 1e-3, std::max(0.0, r + noise(*rng)));
    scan.ranges.push_back(static_cast<float>(r));
  }
  return scan;
}

double SyntheticWorld::distanceToWall(double x, double y) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments_) {
    const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
    const double len2 = ex * ex + ey * ey;
    double t = len2 > 0 ? ((x - s.x0) * ex + (y - s.y0) * ey) / len2 : 0.0;
    t = std::min(1.0, std::max(0.0, t));
    best = std::min(best, std::hypot(x - (s.x0 + t * ex), y - (s.y0 + t * ey)));
  }
  return best;
}

std::vector<Pose2D> trajectory(const std::vector<std::pair<double, double>>& waypoints, double v, double w) {
  const double dt = 0.1;
  std::vector<Pose2D> out{Pose2D{waypoints[0].first, waypoints[0].second, 0.0}};
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    Pose2D p = out.back();
    const double tx = waypoints[i].first, ty = waypoints[i].second;
    const double heading = std::atan2(ty - p.y, tx - p.x);
    while (std::abs(normalizeAngle(heading - p.yaw)) > 1e-9) {
      const double d = normalizeAngle(heading - p.yaw);
      p.yaw = normalizeAngle(p.yaw + std::max(-w * dt, std::min(w * dt, d)));
      out.push_back(p);
    }
    while (std::hypot(tx - p.x, ty - p.y) > 1e-9) {
      const double step = std::min(v * dt, std::hypot(tx - p.x, ty - p.y));
      p.x += step * std::cos(p.yaw);
      p.y += step * std::sin(p.yaw);
      out.push_back(p);
    }
  }
  return out;
}

SyntheticWorld makeOfficeWorld() {
  // Walls 0.15 m thick (so door jambs have faces, as in a floor-plan bitmap).
  // Outer walls 16 x 10 m; corridor y in [-1, 1]; rooms above and below, doors 1 m wide.
  SyntheticWorld w;
  const double t = 0.15;
  auto hwall = [&](double x0, double x1, double y) { w.addBox(x0, y - t / 2, x1, y + t / 2); };
  auto vwall = [&](double x, double y0, double y1) { w.addBox(x - t / 2, y0, x + t / 2, y1); };
  hwall(-2.0, 14.0, -5.0);
  hwall(-2.0, 14.0, 5.0);
  vwall(-2.0, -5.0, 5.0);
  vwall(14.0, -5.0, 5.0);
  // Corridor walls with doors at x in [2, 3] and [9, 10] on both sides.
  for (double y : {-1.0, 1.0}) {
    hwall(-2.0, 2.0, y);
    hwall(3.0, 9.0, y);
    hwall(10.0, 14.0, y);
  }
  // Walls between rooms at x = 6.
  vwall(6.0, 1.0, 5.0);
  vwall(6.0, -5.0, -1.0);
  // Some furniture-like clutter so rooms are not featureless boxes.
  w.addBox(0.0, 3.0, 1.0, 3.6);
  w.addBox(11.0, -4.0, 12.5, -3.2);
  w.addSegment(7.5, 2.5, 8.5, 3.5);
  return w;
}

double alignedFraction(const LogOddsGrid& g, const SyntheticWorld& world, int* occupied_out) {
  int occupied = 0, aligned = 0;
  for (int y = g.knownMin().y; y <= g.knownMax().y; ++y)
    for (int x = g.knownMin().x; x <= g.knownMax().x; ++x) {
      const CellIndex c{x, y};
      if (g.logOdds(c) < logOddsFromProbability(0.65)) continue;
      double cx, cy;
      g.cellCenter(c, &cx, &cy);
      ++occupied;
      if (world.distanceToWall(cx, cy) <= 1.5 * g.resolution()) ++aligned;
    }
  if (occupied_out) *occupied_out = occupied;
  return occupied > 0 ? static_cast<double>(aligned) / occupied : 0.0;
}

}  // namespace testing
}  // namespace slam
}  // namespace stage_like_sim
