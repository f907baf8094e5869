#include "partial_map/on_the_way_pickup.h"

#include <cmath>
#include <memory>

namespace partial_map {

int pickUpOnTheWay(const GridMap& grid, const std::vector<Frontier>& frontiers, const PathDistanceField& from_robot,
                   int chosen, const CostmapParams& costmap, const OnTheWayParams& params,
                   const std::vector<double>& visible_unknown_m2) {
  if (!params.enabled() || chosen < 0 || chosen >= static_cast<int>(frontiers.size())) return chosen;
  const Cell& goal = frontiers[chosen].candidate;
  const double direct = from_robot.lengthTo(goal);
  if (!std::isfinite(direct)) return chosen;
  const double budget = params.detour_m + params.detour_fraction * direct;
  // Grown only when some frontier is nearer than the goal: one Dijkstra per goal request.
  std::unique_ptr<PathDistanceField> from_goal;
  int best = chosen;
  double best_length = direct;
  for (std::size_t k = 0; k < frontiers.size(); ++k) {
    if (static_cast<int>(k) == chosen || frontiers[k].candidate == goal) continue;
    if (params.max_visible_unknown_m2 > 0.0 &&
        (k >= visible_unknown_m2.size() || visible_unknown_m2[k] < 0.0 ||
         visible_unknown_m2[k] >= params.max_visible_unknown_m2))
      continue;
    const double to_frontier = from_robot.lengthTo(frontiers[k].candidate);
    if (!std::isfinite(to_frontier) || to_frontier >= best_length) continue;
    // Cheap bound first: the straight line is no longer than the path.
    const Point2 a = grid.cellCenter(frontiers[k].candidate), b = grid.cellCenter(goal);
    if (to_frontier + std::hypot(a.x - b.x, a.y - b.y) - direct > budget) continue;
    if (!from_goal) from_goal = std::make_unique<PathDistanceField>(grid, goal, costmap);
    const double onward = from_goal->lengthTo(frontiers[k].candidate);
    if (!std::isfinite(onward) || to_frontier + onward - direct > budget) continue;
    best = static_cast<int>(k);
    best_length = to_frontier;
  }
  return best;
}

}  // namespace partial_map
