// Which frontiers are worth a goal. Algorithm 2 (thesis §4.2.1) keeps every reachable frontier of a
// minimum size; after ~99 % of a building is mapped that leaves frontiers that lead nowhere: the
// unseen inside of thick walls and the shadows of corners along mapped walls (a few cells of
// unknown behind them), and openings the laser sees through but the robot's disc cannot pass.
// doc/measurements/2026-12-18-exploration-tail.md measured them: half of an exploration's time went to such goals. Each
// rule drops a frontier with its reason (counted in summary.json frontiers_dropped); every rule is
// off at its zero value, which is the thesis's behaviour (launch profile:=thesis).
#pragma once
#include <string>
#include <vector>

#include "partial_map/frontier_detection.h"
#include "partial_map/frontier_properties.h"

namespace partial_map {

extern const char* const kDropTooSmall;      // "too_small"
extern const char* const kDropUnreachable;   // "unreachable"
extern const char* const kDropLittleUnknown; // "little_unknown"

struct FrontierRules {
  // explore_lite's min_frontier_size: cells x resolution [m] below this are dropped ("too_small").
  double min_size_m = 0.0;
  // Drop frontiers the robot's disc cannot get to through known free space ("unreachable",
  // FootprintReach): seen through a gap narrower than the robot.
  bool drop_unreachable = false;
  // A frontier is explored when the unknown area visible from its goal (one ray-cast view at
  // `laser_range`, rays passing unknown cells and stopping at occupied ones) is below this [m^2]
  // ("little_unknown").
  double min_visible_unknown_m2 = 0.0;
  double robot_radius = 0.2;   // [m] the disc of drop_unreachable
  double laser_range = 10.0;   // [m] of the visible area
  bool any() const { return min_size_m > 0.0 || drop_unreachable || min_visible_unknown_m2 > 0.0; }
};

struct DroppedFrontier {
  Frontier frontier;
  FrontierProperties properties;  // what the rules measured (cells, size, reachability, visible area)
  std::string reason;
};

// Applies the rules in that order (cheapest first) to frontiers whose candidates are in place:
// kept ones stay in *frontiers (order kept), the others go to *dropped with the first rule they
// failed. `start` is where the robot's search starts (the robot's free cell).
void applyFrontierRules(const GridMap& grid, const Cell& start, const FrontierRules& rules,
                        std::vector<Frontier>* frontiers, std::vector<DroppedFrontier>* dropped);

}  // namespace partial_map
