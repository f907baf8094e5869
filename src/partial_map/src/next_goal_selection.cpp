#include "partial_map/next_goal_selection.h"

#include <algorithm>

namespace partial_map {

// Thesis §4.2.5, Algorithm 4.
int selectBestLocation(const std::vector<FrontierEvaluation>& evaluations) {
  int best = -1;
  for (std::size_t k = 0; k < evaluations.size(); ++k) {
    if (!evaluations[k].evaluated) continue;
    if (best < 0 || evaluations[k].utility > evaluations[best].utility) best = static_cast<int>(k);
  }
  return best;
}

std::vector<Frontier> detectReachableFrontiers(const GridMap& grid, const Cell& robot, const GoalBlacklist& blacklist,
                                               const NextGoalParams& params, Cell* start, std::string* message) {
  *start = robot;
  if (!grid.isFree(robot) && !grid.nearestFreeCell(robot, params.robot_search_radius_cells, start)) {
    *message = "the robot's cell and its surroundings are not free in the map";
    return {};
  }
  auto excluded = [&](const Cell& c) { return blacklist.size() > 0 && blacklist.contains(grid.cellCenter(c)); };
  std::vector<Frontier> frontiers = detectFrontiers(grid, *start, params.frontier, excluded);
  if (frontiers.empty()) *message = "no reachable frontier";
  return frontiers;
}

ExplorableFrontiers explorableFrontiers(const GridMap& grid, const Cell& robot, const GoalBlacklist& blacklist,
                                        const NextGoalParams& params, bool path_lengths) {
  ExplorableFrontiers out;
  out.frontiers = detectReachableFrontiers(grid, robot, blacklist, params, &out.start, &out.message);
  if (out.frontiers.empty()) return out;
  out.distances = path_lengths ? std::make_unique<PathDistanceField>(grid, out.start, params.costmap)
                               : std::make_unique<PathDistanceField>(PathDistanceField::reachOnly(grid, out.start, params.costmap));
  out.candidates_moved = moveCandidatesToClearance(grid, *out.distances, params.goal_clearance, &out.frontiers);
  // A moved candidate can lie farther than the blacklist radius from every cell of its frontier,
  // so the blacklist applies to the candidates too: a goal that failed, or was reached without its
  // frontier going away, is not handed out again.
  if (blacklist.size() > 0) {
    out.frontiers.erase(std::remove_if(out.frontiers.begin(), out.frontiers.end(),
                                       [&](const Frontier& f) { return blacklist.contains(grid.cellCenter(f.candidate)); }),
                        out.frontiers.end());
    if (out.frontiers.empty()) {
      out.message = "no reachable frontier (the remaining candidates are blacklisted)";
      return out;
    }
  }
  applyFrontierRules(grid, out.start, params.rules, &out.frontiers, &out.dropped);
  if (out.frontiers.empty()) out.message = "no frontier left to explore (" + std::to_string(out.dropped.size()) + " dropped by the frontier rules)";
  return out;
}

// Thesis §4.2, Algorithm 1.
NextGoalResult selectNextGoal(const GridMap& grid, const Cell& robot, ExplorationStrategy& strategy,
                              const GoalBlacklist& blacklist, const NextGoalParams& params) {
  NextGoalResult out;
  ExplorableFrontiers set = explorableFrontiers(grid, robot, blacklist, params);
  out.frontiers = std::move(set.frontiers);
  out.dropped = std::move(set.dropped);
  out.candidates_moved = set.candidates_moved;
  out.message = set.message;
  if (out.frontiers.empty()) return out;
  const Cell start = set.start;
  const PathDistanceField& distances = *set.distances;
  if (params.describe_frontiers) {
    const FootprintReach reach(grid, start, params.costmap.robot_radius);
    out.properties = describeFrontiers(grid, start, out.frontiers, distances, reach, true, params.describe_range);
  }
  const StrategyContext ctx{grid, start, out.frontiers, distances, params.distance_metric,
                            params.gain_normalization_floor};
  out.strategy = strategy.evaluate(ctx);
  if (out.strategy.early_stop) {
    out.status = GoalStatus::kEarlyStop;
    out.message = "early stop: every partial room's external area is below the threshold";
    return out;
  }
  const int choice = selectBestLocation(out.strategy.evaluations);
  if (choice < 0) {
    out.message = "no frontier could be evaluated";
    return out;
  }
  std::vector<double> visible;
  if (params.on_the_way.enabled() && params.on_the_way.max_visible_unknown_m2 > 0.0) {
    if (out.properties.empty()) {
      const FootprintReach reach(grid, start, params.costmap.robot_radius);
      out.properties = describeFrontiers(grid, start, out.frontiers, distances, reach, true, params.describe_range);
    }
    for (const FrontierProperties& p : out.properties) visible.push_back(p.visible_unknown_m2);
  }
  const int best = pickUpOnTheWay(grid, out.frontiers, distances, choice, params.costmap, params.on_the_way, visible);
  out.strategy_choice_id = out.frontiers[choice].id;
  out.status = GoalStatus::kGoal;
  out.chosen_frontier_id = out.frontiers[best].id;
  out.goal = out.frontiers[best].candidate;
  return out;
}

}  // namespace partial_map
