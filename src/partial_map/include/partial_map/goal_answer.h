// The answer to one exploration/next_goal request (doc/interfaces.md; thesis §5.3) as the goal loop reads it,
// without ROS, and what the navigator derives from it: how the goal was chosen (goals.csv), the
// decisions.jsonl line, and the distances the frontier watch compares (goal_monitor.h).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "partial_map/decision_log.h"
#include "partial_map/exploration_metrics.h"
#include "partial_map/frontier_properties.h"
#include "partial_map/goal_pose.h"
#include "partial_map/grid_map.h"

namespace partial_map {

// A frontier of the answer (thesis §4.2.1): its cells and candidate location (§4.2.2), map frame.
struct AnswerFrontier {
  int id = 0;
  std::vector<Point2> cells;
  Point2 candidate;
};

// A strategy's evaluation of one frontier (thesis §4.2.4, Eq. 4.1).
struct AnswerGain {
  double gain = -1.0, utility = 0.0;
  bool evaluated = false;
};

// The frontier properties the exploration node measured, and the frontier rule that dropped it.
struct AnswerProperties {
  FrontierProperties properties;
  std::string dropped_reason;
};

enum class AnswerStatus { kGoal, kNoFrontiers, kEarlyStop };

struct GoalAnswer {
  // The request.
  bool ok = false;               // the call went through (false: the service failed or is gone)
  bool interrupted = false;      // a first call failed (exploration node gone); `ok` is the retry's
  bool frontiers_only = false;   // a check of the current goal's frontier, no goal asked for
  unsigned long map_count = 0;   // the navigator's /map count when it asked
  Point2 robot;                  // where the robot was when it asked
  float map_resolution = 0.0f;   // of the request's map (float, as OccupancyGrid carries it)
  std::optional<GridMap> map;    // the request's map, for the decisions.jsonl crop (goal answers)
  // The response.
  AnswerStatus status = AnswerStatus::kGoal;
  GoalPose goal;
  int chosen_frontier_id = -1;
  std::vector<AnswerFrontier> frontiers;
  std::vector<AnswerGain> gains;                // one per frontier when the strategy ran
  std::vector<AnswerProperties> properties;     // one per frontier when measured
  std::vector<AnswerFrontier> dropped_frontiers;
  std::vector<AnswerProperties> dropped_properties;
  bool fallback = false;
  std::string fallback_reason;     // the strategy's wording (exploration_strategy.h), when fallback
  double layout_latency_s = -1.0;  // negative: the layout service was not called
  bool layout_early_stop = false;  // §4.4's rule held on this request's layout
};

// Distance [m] from `p` to the nearest cell of any of `frontiers`; infinity when there is none.
double distanceToFrontierCells(const std::vector<AnswerFrontier>& frontiers, const Point2& p);

// The goal's distance to the nearest cell of the frontier it was chosen for; -1 when that frontier
// is not in the answer (GoalFrontierWatch::reset).
double chosenFrontierDistance(const GoalAnswer& a);

// goals.csv's GoalChoice columns: `now`, and the chosen frontier's properties when measured.
GoalChoice goalChoice(const GoalAnswer& a, const RunMoment& now);

// summary.json fallbacks_by_reason's key for a fallback's reason (the free text the strategies and the
// layout client word it in): no_layout_service, no_partial_room, layout_timeout, layout_call_failed,
// layout_refused, layout_no_map, layout_failed (another layout error) or other. Short and stable, so
// scripts and the harness's report count them across runs whatever the wording's details (the
// service name, the timeout, map_analyzer's error text).
std::string fallbackReasonKey(const std::string& reason);

// decisions.jsonl's line for a goal request: its frontiers (kept and dropped), what became of the
// answer (`action`) and, for a goal, a map crop around it.
GoalRequestEntry goalRequestEntry(const GoalAnswer& a, const GoalChoice& choice, const std::string& action);

}  // namespace partial_map
