// Frontiers on the way to the strategy's choice are visited first (beyond the thesis, for every
// strategy; doc/exploration_node.md `~pickup_detour`, doc/measurements/2026-12-18-exploration-tail.md
// section 5). A weighted-sum strategy leaves small frontiers behind when a larger one wins farther
// away; they shrink to pockets, and the last percent of the run is a tour back to them. Taking a
// frontier whose detour is small while the robot passes costs that detour; leaving it costs a
// return trip later.
#pragma once
#include <vector>

#include "partial_map/frontier_detection.h"
#include "partial_map/grid_map.h"
#include "partial_map/path_distance.h"

namespace partial_map {

struct OnTheWayParams {
  // A frontier is on the way when going robot -> it -> the chosen goal is longer than going to the
  // chosen goal directly by at most detour_m + detour_fraction * (the direct path length).
  double detour_m = -1.0;        // [m]; negative: off (the thesis: the strategy's choice is the goal)
  double detour_fraction = 0.0;  // of the path to the chosen goal
  // Only frontiers that see less unknown area than this are picked up (the ones that would be left as
  // pockets); larger ones stay the strategy's to order. Zero or negative: no limit.
  double max_visible_unknown_m2 = 0.0;
  bool enabled() const { return detour_m >= 0.0; }
};

// The frontier to drive to instead of frontiers[chosen]: among the frontiers nearer to the robot
// (path length from `from_robot`) than the chosen one and within the detour budget, the nearest;
// `chosen` itself when there is none or the rule is off. The leg from a frontier to the chosen goal
// is the path length through the known free space (a field grown from the chosen candidate with
// `costmap`), so a frontier behind a wall next to the goal is not taken for one on the way.
// `visible_unknown_m2` (one per frontier, frontier_properties.h) is needed when
// params.max_visible_unknown_m2 > 0; a frontier without a value is not picked up.
int pickUpOnTheWay(const GridMap& grid, const std::vector<Frontier>& frontiers, const PathDistanceField& from_robot,
                   int chosen, const CostmapParams& costmap, const OnTheWayParams& params,
                   const std::vector<double>& visible_unknown_m2 = {});

}  // namespace partial_map
