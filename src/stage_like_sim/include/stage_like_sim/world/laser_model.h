// A planar laser: one exact grid ray per beam, Gaussian range noise, Stage's
// conventions for LaserScan (angle_min = -fov/2, increment = fov/(samples-1),
// readings clamped to [range_min, range_max], no return reported as range_max).
#pragma once

#include <random>
#include <vector>

#include "stage_like_sim/world/grid_map.h"
#include "stage_like_sim/geometry/pose2d.h"

namespace stage_like_sim {

struct LaserConfig {
  double range_min = 0.0, range_max = 10.0;
  double fov = 270.0 * M_PI / 180.0;
  int samples = 541;
  double noise_sigma = 0.01;  // metres
  Pose2D mount;               // base_link -> base_laser
  double angleMin() const { return -fov / 2; }
  double angleIncrement() const { return samples > 1 ? fov / (samples - 1) : 0.0; }
};

class LaserModel {
 public:
  explicit LaserModel(const LaserConfig& config);
  // Ranges for a robot at `robot` (world frame), written to `ranges`. `clearance_m`, when given,
  // is the grid's clearance field (DiscCollisionChecker::clearance), with which the beams skip free
  // space (castRayWithClearance: the same ranges, bit for bit).
  void scan(const GridMap& grid, const Pose2D& robot, std::mt19937_64& rng, std::vector<float>& ranges,
            const float* clearance_m = nullptr) const;
  const LaserConfig& config() const { return config_; }

 private:
  LaserConfig config_;
};

}  // namespace stage_like_sim
