// The ground truth used to measure exploration (doc/interfaces.md, Measurements): the free cells the
// robot can reach from its start pose. Configuration space: cells whose centre
// is at least robot radius + half a cell from every obstacle cell centre
// (exact distance transform). Flood fill (4-connected) from the start cell
// gives the reachable robot positions; the reachable area is every free cell
// whose centre lies within one robot radius of a reachable position, i.e. the
// space the robot's body can sweep (so the strip along walls counts, rooms
// behind too-narrow gaps do not).
#pragma once

#include <cstdint>
#include <vector>

#include "stage_like_sim/world/grid_map.h"

namespace stage_like_sim {

struct ReachableArea {
  enum Cell : uint8_t { Obstacle = 0, Unreachable = 1, Reachable = 2 };
  std::vector<uint8_t> cells;  // per grid cell
  size_t reachable_cells = 0;
  double area_m2 = 0.0;
};

// `clearance_m`: optional precomputed DiscCollisionChecker::clearance() of the same grid (saves a transform).
ReachableArea computeReachableArea(const GridMap& grid, double start_x, double start_y, double robot_radius,
                                   const std::vector<float>* clearance_m = nullptr);

}  // namespace stage_like_sim
