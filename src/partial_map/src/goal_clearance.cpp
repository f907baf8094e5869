#include "partial_map/goal_clearance.h"

#include <cmath>
#include <limits>

namespace partial_map {

namespace {

// No unknown cell closer than `radius` [m] (Euclidean, cell centres): a local scan, as only the
// few hundred cells around each candidate are asked.
bool awayFromUnknown(const GridMap& grid, const Cell& c, double radius) {
  const double r_cells = radius / grid.resolution();
  const int k = static_cast<int>(std::ceil(r_cells - 1e-9));
  const double r2 = r_cells * r_cells - 1e-9;
  for (int dy = -k; dy <= k; ++dy)
    for (int dx = -k; dx <= k; ++dx) {
      if (dx * dx + dy * dy >= r2) continue;
      const int x = c.x + dx, y = c.y + dy;
      if (grid.inBounds(x, y) && grid.isUnknown(x, y)) return false;
    }
  return true;
}

bool nearestQualifying(const GridMap& grid, const PathDistanceField& distances, const Cell& candidate,
                       const GoalClearanceParams& p, double unknown_clearance, Cell* out) {
  auto qualifies = [&](const Cell& c) {
    // A small tolerance: chamfer distances of exactly `clearance` must pass.
    return grid.isFree(c) && distances.clearanceAt(c) + 1e-9 >= p.clearance &&
           distances.distanceTo(c) < PathDistanceField::kUnreachable &&
           (unknown_clearance <= 0.0 || awayFromUnknown(grid, c, unknown_clearance));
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

}  // namespace

bool cellWithClearance(const GridMap& grid, const PathDistanceField& distances, const Cell& candidate,
                       const GoalClearanceParams& p, Cell* out) {
  return (p.unknown_clearance > 0.0 && nearestQualifying(grid, distances, candidate, p, p.unknown_clearance, out)) ||
         nearestQualifying(grid, distances, candidate, p, 0.0, out);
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
