// Path distances from the robot to every cell, by one Dijkstra search over a costmap-like grid
// (doc/thesis_choices.md item 4: the L of the utility). Computed once per request, read for every candidate.
#pragma once
#include <limits>
#include <vector>

#include "partial_map/grid_map.h"

namespace partial_map {

struct CostmapParams {
  double robot_radius = 0.2;      // [m] cells closer to an obstacle than this are "lethal"
  double inflation_radius = 0.4;  // [m] cost decays from lethal to nothing over this band
  double lethal_factor = 10.0;    // step cost multiplier inside robot_radius (passable: SLAM noise)
  double inflation_factor = 3.0;  // extra multiplier at robot_radius, falling linearly to 0 at inflation_radius
};

// Distance [m] from each cell to the nearest occupied cell (8-connected chamfer approximation),
// capped at `cap` [m].
std::vector<double> obstacleDistance(const GridMap& grid, double cap);

class PathDistanceField {
 public:
  PathDistanceField(PathDistanceField&&) = default;
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();
  // 8-connected Dijkstra over free cells from `start`; the cost of a step is its length [m]
  // times the costmap multiplier of the cell entered, so paths keep away from walls as move_base's do.
  PathDistanceField(const GridMap& grid, const Cell& start, const CostmapParams& params);
  // Reachability and clearance only (no Dijkstra): distanceTo / lengthTo are 0 for every cell the
  // full field reaches (8-connected without corner cutting = 4-connected) and kUnreachable
  // elsewhere. For the navigator's frontier check, which places candidates but scores nothing.
  static PathDistanceField reachOnly(const GridMap& grid, const Cell& start, const CostmapParams& params);
  // Cost-weighted path length [m], or kUnreachable.
  double distanceTo(const Cell& c) const;
  // Geometric length [m] of that cheapest path (what the robot drives), or kUnreachable.
  double lengthTo(const Cell& c) const;
  // Distance [m] from `c` to the nearest occupied cell, capped at inflation_radius + one cell
  // (the obstacleDistance the costmap multiplier was built from); 0 outside the grid.
  double clearanceAt(const Cell& c) const;

 private:
  PathDistanceField() = default;
  int width_ = 0;
  int height_ = 0;
  std::vector<double> dist_;
  std::vector<double> length_;
  std::vector<double> obstacle_;
};

}  // namespace partial_map
