// Exact collision test between the robot's disc footprint and the obstacle
// cells (squares) of the ground-truth grid.
#pragma once

#include <vector>

#include "stage_like_sim/world/grid_map.h"

namespace stage_like_sim {

// Direct test (no precomputation): does the disc at (x, y) overlap an obstacle
// cell with positive area, or leave the grid?
bool discOverlapsObstacle(const GridMap& grid, double x, double y, double radius);

// The same test with a precomputed clearance map for a fast accept far from walls.
class DiscCollisionChecker {
 public:
  DiscCollisionChecker(const GridMap& grid, double radius);
  // True if the disc centred at (x, y) overlaps an obstacle cell with positive
  // area or leaves the grid.
  bool collides(double x, double y) const;
  double radius() const { return radius_; }
  // Per cell: metres from its centre to the nearest obstacle cell centre, the
  // outside of the grid counting as obstacle.
  const std::vector<float>& clearance() const { return clearance_; }

 private:
  const GridMap& grid_;
  double radius_;
  std::vector<float> clearance_;  // metres from each cell centre to the nearest obstacle cell centre
};

}  // namespace stage_like_sim
