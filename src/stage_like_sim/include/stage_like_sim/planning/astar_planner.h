// Global planner: A* on the costmap, 8-connected, with the octile-distance heuristic (admissible
// because every step costs at least its length). Step costs follow global_planner's
// neutral_cost + cost_factor * cost rule, so paths keep to the middle of doors and corridors.
#pragma once

#include <cstdint>
#include <vector>

#include "stage_like_sim/planning/costmap.h"

namespace stage_like_sim {
namespace planning {

struct AStarParams {
  double cost_factor = 3.0;     // weight of the inflated cost (global_planner's cost_factor)
  double neutral_cost = 50.0;   // cost of one free cell (global_planner's neutral_cost)
  double unknown_cost = 50.0;   // costmap value assumed for unknown cells (0 = as cheap as free space)
  double start_escape_radius = 0.3;  // m: inscribed (not lethal) cells this close to the start are passable,
                                     // so a robot pushed near a wall by a map correction can leave it
};

struct PlanResult {
  bool found = false;
  std::vector<int> cells;         // cell indices, start first, goal last
  std::vector<Point2D> points;    // cell centres in world coordinates
  double cost = 0.0;              // in cell lengths weighted by the step weights
  std::size_t expansions = 0;
};

class AStarPlanner {
 public:
  explicit AStarPlanner(AStarParams params = AStarParams()) : params_(params) {}

  // Plans between two cells. Returns found == false when no sequence of traversable cells joins them
  // (the goal must itself be traversable; see goal_validation.h for picking a reachable goal cell).
  PlanResult plan(const Costmap& costmap, int start_x, int start_y, int goal_x, int goal_y);

  // Weight of entering a cell (>= 1, 1 for free known space).
  double cellWeight(const Costmap& costmap, int index) const;

  const AStarParams& params() const { return params_; }

 private:
  AStarParams params_;
  // Search buffers reused between calls (sized to the grid); stamps avoid clearing them.
  std::vector<float> g_;
  std::vector<int32_t> parent_;
  std::vector<uint32_t> stamp_;
  std::vector<uint8_t> closed_;
  uint32_t generation_ = 0;
};

}  // namespace planning
}  // namespace stage_like_sim
