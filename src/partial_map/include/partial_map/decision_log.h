// The navigator's per-request log (decisions.jsonl beside goals.csv): every goal request with the
// frontiers it saw and what became of its answer, and every frontier check while driving with how
// far the current goal was from the nearest frontier cell. One JSON object a line. It is what
// doc/measurements/2026-12-18-exploration-tail.md reads to tell what the goals after 99 % explored were aimed at.
#pragma once
#include <string>
#include <vector>

#include "partial_map/frontier_properties.h"
#include "partial_map/grid_map.h"

namespace partial_map {

struct LoggedFrontier {
  FrontierProperties properties;
  Point2 candidate;
  double gain = -1.0, utility = 0.0;
  bool evaluated = false;
  std::string dropped_reason;  // empty when kept
};

struct GoalRequestEntry {
  double sim_time_s = 0, explored_pct = 0;
  Point2 robot;
  std::string status;   // GOAL | NO_FRONTIERS | EARLY_STOP
  std::string action;   // what the navigator did: sent, pending, same_target, finished, ...
  int chosen_frontier_id = -1;
  Point2 goal;
  std::vector<LoggedFrontier> frontiers;
  std::vector<std::string> crop;  // asciiCrop around the goal (empty when no goal)
};

struct FrontierCheckEntry {
  double sim_time_s = 0, explored_pct = 0;
  int frontiers = 0;
  double goal_to_frontier_m = -1.0;  // current goal to the nearest frontier cell; negative = none
  std::string action;                // kept | preempted | ...
};

// Rows of the grid around `centre` (2*half+1 square, top row first as drawn): '#' occupied, '.'
// free, '?' unknown, ' ' outside the grid; `marks` overwrite cells ('F' frontier, 'G' goal, 'R' robot).
std::vector<std::string> asciiCrop(const GridMap& grid, const Cell& centre, int half,
                                   const std::vector<std::pair<Cell, char>>& marks);

class DecisionLog {
 public:
  void add(const GoalRequestEntry& e);
  void add(const FrontierCheckEntry& e);
  const std::vector<std::string>& lines() const { return lines_; }
  bool write(const std::string& path) const;

 private:
  std::vector<std::string> lines_;
};

}  // namespace partial_map
