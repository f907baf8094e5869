// Goals the planner accepts. Algorithm 3's middle cell often lies against a wall (a frontier ends
// where the scanned wall ends, and doorway frontiers span the whole opening), where move_base
// rejects it as lethal: most of our goal failures were such rejections. This moves a candidate to
// the nearest reachable free cell with the robot's clearance; an extension of thesis §4.2.2 that
// is disabled by clearance = 0. A goal right on the frontier also fails when the wall behind the
// frontier appears next to it as the robot approaches, so the goal is preferably also kept
// `unknown_clearance` back from unknown cells (within laser range the robot still sees past it).
#pragma once
#include <vector>

#include "partial_map/frontier_detection.h"
#include "partial_map/path_distance.h"

namespace partial_map {

struct GoalClearanceParams {
  double clearance = 0.3;          // [m] minimum distance from the goal to the nearest occupied cell; 0 = off
  double search_radius = 1.0;      // [m] how far from the middle cell the goal may move
  double unknown_clearance = 0.3;  // [m] preferred distance to the nearest unknown cell; 0 = off
};

// The free cell nearest (Euclidean) to `candidate` within `search_radius` whose clearance is at
// least `clearance` and which `distances` reaches; `candidate` itself when it qualifies. Cells
// also `unknown_clearance` away from unknown cells are preferred; when none is in range the
// unknown clearance is dropped. False (and `out` untouched) when no cell qualifies.
bool cellWithClearance(const GridMap& grid, const PathDistanceField& distances, const Cell& candidate,
                       const GoalClearanceParams& params, Cell* out);

// Applies cellWithClearance to every frontier's candidate; candidates with no qualifying cell keep
// the middle cell (the planner may still reach it). Returns how many candidates moved.
int moveCandidatesToClearance(const GridMap& grid, const PathDistanceField& distances,
                              const GoalClearanceParams& params, std::vector<Frontier>* frontiers);

}  // namespace partial_map
