// Algorithm 1 of thesis §4.2 (SELECTNEXTTARGETLOCATION): frontiers, candidates, evaluation by a
// strategy, and the argmax of Algorithm 4.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "partial_map/frontier_detection.h"
#include "partial_map/frontier_properties.h"
#include "partial_map/frontier_rules.h"
#include "partial_map/goal_blacklist.h"
#include "partial_map/goal_clearance.h"
#include "partial_map/on_the_way_pickup.h"
#include "partial_map/path_distance.h"
#include "partial_map/strategies/exploration_strategy.h"

namespace partial_map {

enum class GoalStatus { kGoal = 0, kNoFrontiers = 1, kEarlyStop = 2 };

struct NextGoalParams {
  FrontierParams frontier;
  CostmapParams costmap;
  int robot_search_radius_cells = 5;  // the robot's cell may read occupied through SLAM noise
  DistanceMetric distance_metric = DistanceMetric::kPath;  // d of Eq. 4.1 (thesis: Euclidean)
  double gain_normalization_floor = 0.0;  // m^2 (utility.h normalizedGains; thesis 0)
  GoalClearanceParams goal_clearance;  // candidates moved off walls before they are scored
  FrontierRules rules;                  // frontiers not worth a goal, dropped with a reason
  OnTheWayParams on_the_way;            // a frontier on the way to the strategy's choice goes first
  // Properties of every frontier for the decision log (frontier_properties.h); the visible unknown
  // area is one ray-cast view per candidate at this range.
  bool describe_frontiers = true;
  double describe_range = 10.0;
};

struct NextGoalResult {
  GoalStatus status = GoalStatus::kNoFrontiers;
  std::vector<Frontier> frontiers;
  std::vector<FrontierProperties> properties;  // one per frontier when params.describe_frontiers
  std::vector<DroppedFrontier> dropped;        // frontiers a rule dropped (not in `frontiers`)
  StrategyResult strategy;
  int chosen_frontier_id = -1;
  int strategy_choice_id = -1;  // the strategy's argmax; differs from chosen_frontier_id after a pickup
  Cell goal;
  int candidates_moved = 0;  // candidates moved to a cell with clearance (goal_clearance.h)
  std::string message;  // why there is no goal, for the log
};

// The first step of Algorithm 1: the robot's cell (or the nearest free cell around it, SLAM noise),
// then the reachable frontiers without the blacklisted cells. *start receives the cell the search
// started from; an empty result has its reason in *message.
std::vector<Frontier> detectReachableFrontiers(const GridMap& grid, const Cell& robot, const GoalBlacklist& blacklist,
                                               const NextGoalParams& params, Cell* start, std::string* message);

// The frontiers a goal may be chosen from (Algorithm 1 before the strategy): the reachable ones
// (detectReachableFrontiers), their candidates moved to the goal clearance, the blacklist applied to
// the candidates too, then the frontier rules. The navigator's check while driving and the goal
// request both use it, so the check never drops a frontier the request would choose.
struct ExplorableFrontiers {
  Cell start;                                // where the search started (the robot's free cell)
  std::vector<Frontier> frontiers;
  std::vector<DroppedFrontier> dropped;
  std::unique_ptr<PathDistanceField> distances;  // null when the robot has no free cell
  int candidates_moved = 0;
  std::string message;                       // why there is none, for the log
};
// `path_lengths` false: the distances field only knows reachability and clearance
// (PathDistanceField::reachOnly), all the check needs; the same frontiers come out.
ExplorableFrontiers explorableFrontiers(const GridMap& grid, const Cell& robot, const GoalBlacklist& blacklist,
                                        const NextGoalParams& params, bool path_lengths = true);

// Index of the evaluated entry with the largest utility (Algorithm 4), -1 when none is evaluated.
int selectBestLocation(const std::vector<FrontierEvaluation>& evaluations);

NextGoalResult selectNextGoal(const GridMap& grid, const Cell& robot, ExplorationStrategy& strategy,
                              const GoalBlacklist& blacklist, const NextGoalParams& params);

}  // namespace partial_map
