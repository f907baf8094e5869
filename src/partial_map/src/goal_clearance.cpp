#include "partial_map/goal_clearance.h"

#include <cmath>
#include <limits>

namespace partial_map {

bool cellWithClearance(const GridMap& grid, const PathDistanceField& distances, const Cell& candidate,
                       const GoalClearanceParams& p, Cell* out) {
  auto qualifies = [&](const Cell& c) {
    // A small tolerance: chamfer distances of exactly `clearance` must pass.
    return grid.isFree(c) && distances.clearanceAt(c) + 1e-9 >= p.clearance &&
           distances.distanceTo(c) < PathDistanceField::kUnreachable;
  };
  if (qualifies(candidate)) {
    *out = candidate;
    return true;
  }
  const int r = static_cast<int>(std::floor(p.search_radius / grid.resolution()));
  long best_d2 = std::numeric_limits<long>::max();
  bool found = false;
  // A disc scan, not a flood: a few hundred cells per frontier, and the nearest in straight line
  // is what keeps the goal at the frontier the strategy scored.
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const long d2 = static_cast<long>(dx) * dx + static_cast<long>(dy) * dy;
      if (d2 > static_cast<long>(r) * r || d2 >= best_d2) continue;
      const Cell c{candidate.x + dx, candidate.y + dy};
      if (!qualifies(c)) continue;
      best_d2 = d2;
      *out = c;
      found = true;
    }
  return found;
}

int moveCandidatesToClearance(const GridMap& grid, const PathDistanceField& distances,
                              const GoalClearanceParams& params, std::vector<Frontier>* frontiers) {
  if (params.clearance <= 0.0) return 0;
  int moved = 0;
  for (Frontier& f : *frontiers) {
    Cell goal;
    if (cellWithClearance(grid, distances, f.candidate, params, &goal) && goal != f.candidate) {
      f.candidate = goal;
      ++moved;
    }
  }
  return moved;
}

}  // namespace partial_map
