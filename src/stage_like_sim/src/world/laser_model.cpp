// Laser beams by exact grid ray casting (see laser_model.h).
#include "stage_like_sim/world/laser_model.h"

#include <algorithm>
#include <cmath>

#include "stage_like_sim/world/ray_casting.h"

namespace stage_like_sim {

LaserModel::LaserModel(const LaserConfig& config) : config_(config) {}

void LaserModel::scan(const GridMap& grid, const Pose2D& robot, std::mt19937_64& rng,
                      std::vector<float>& ranges, const float* clearance_m) const {
  const Pose2D laser = compose(robot, config_.mount);
  ranges.resize(config_.samples);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double a0 = laser.yaw + config_.angleMin(), inc = config_.angleIncrement();
  for (int i = 0; i < config_.samples; ++i) {
    const double d = castRayWithClearance(grid, laser.x, laser.y, a0 + i * inc, config_.range_max, clearance_m);
    double r;
    if (std::isinf(d)) {
      r = config_.range_max;  // no return, as Stage reports it
    } else {
      r = d + (config_.noise_sigma > 0 ? config_.noise_sigma * noise(rng) : 0.0);
      r = std::clamp(r, config_.range_min, config_.range_max);
    }
    ranges[i] = static_cast<float>(r);
  }
}

}  // namespace stage_like_sim
