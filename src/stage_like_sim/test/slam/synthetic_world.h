// Test fixture: a world of wall segments with an exact laser ray caster, so the
// SLAM tests know the ground truth (walls, poses) exactly and need no simulator.
#pragma once

#include <random>
#include <utility>
#include <vector>

#include "stage_like_sim/slam/laser_scan.h"
#include "stage_like_sim/slam/log_odds_grid.h"
#include "stage_like_sim/geometry/pose2d.h"

namespace stage_like_sim {
namespace slam {
namespace testing {

struct Segment {
  double x0, y0, x1, y1;
};

struct LaserConfig {
  int beams = 541;
  double fov = 1.5 * M_PI;  // 270 degrees
  double range_max = 10.0;
  double sigma = 0.01;      // range noise [m]
};

class SyntheticWorld {
 public:
  void addSegment(double x0, double y0, double x1, double y1) { segments_.push_back({x0, y0, x1, y1}); }
  // Axis-aligned rectangle outline.
  void addBox(double xmin, double ymin, double xmax, double ymax);

  // Distance along the ray to the nearest wall, +inf when none within max_range.
  double castRay(double x, double y, double angle, double max_range) const;
  // A scan from laser_pose (world frame); misses are reported as range_max, as Stage does.
  LaserScan2D scan(const Pose2D& laser_pose, const LaserConfig& config, std::mt19937* rng) const;
  // Distance from a point to the nearest wall segment.
  double distanceToWall(double x, double y) const;

  const std::vector<Segment>& segments() const { return segments_; }

 private:
  std::vector<Segment> segments_;
};

// Share of the grid's occupied cells (p >= 0.65) within 1.5 cells of a wall of `world` (the rostest's
// "within one cell" with half a cell for the wall's own thickness); *occupied_out gets their number.
double alignedFraction(const LogOddsGrid& g, const SyntheticWorld& world, int* occupied_out = nullptr);

// A 16 m x 10 m building with 0.15 m thick walls: a corridor along y = 0 and four rooms with doors.
SyntheticWorld makeOfficeWorld();

// Ground-truth poses at 10 Hz of a robot turning on the spot (w [rad/s]) then driving straight
// (v [m/s]) between waypoints, starting at the first waypoint facing +x.
std::vector<Pose2D> trajectory(const std::vector<std::pair<double, double>>& waypoints, double v, double w);

}  // namespace testing
}  // namespace slam
}  // namespace stage_like_sim
