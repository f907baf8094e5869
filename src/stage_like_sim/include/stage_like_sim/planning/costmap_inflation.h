// Building the costmap from an occupancy grid the way costmap_2d's static + inflation layers do:
// occupied cells are lethal, cells whose footprint would touch an obstacle are inscribed, and the
// cost decays with the distance to the nearest obstacle down to zero at the inflation radius.
#pragma once

#include <cstdint>

#include "stage_like_sim/planning/costmap.h"

namespace stage_like_sim {
namespace planning {

struct InflationParams {
  double robot_radius = 0.2;        // m (thesis robot: disc of 0.2 m)
  double inflation_radius = 0.4;    // m (thesis §6.2)
  double cost_scaling_factor = 10;  // 1/m, exponential decay rate as costmap_2d's cost_scaling_factor
  int occupied_threshold = 65;      // occupancy >= this is an obstacle (map_server's occupied_thresh 0.65)
};

// Cost of a free cell whose centre is at distance d (m) from the nearest obstacle cell's square.
uint8_t inflatedCost(double d, const InflationParams& params);

// Throws std::invalid_argument on a grid whose size does not match its data or has a bad resolution.
Costmap inflateOccupancyGrid(const OccupancyGrid& grid, const InflationParams& params);

}  // namespace planning
}  // namespace stage_like_sim
