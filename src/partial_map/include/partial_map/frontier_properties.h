// What a frontier is worth as a goal, measured on the map of one request: how big it is, how far the
// robot drives to it, how much unknown it borders, and whether the robot's disc can get to it through
// known free space. Logged with every goal decision (navigator goals.csv / decisions.jsonl) and read
// by the frontier rules (frontier_rules.h). Not part of the thesis: the data behind
// doc/measurements/2026-12-18-exploration-tail.md.
#pragma once
#include <vector>

#include "partial_map/frontier_detection.h"
#include "partial_map/path_distance.h"

namespace partial_map {

struct FrontierProperties {
  int frontier_id = 0;
  int cells = 0;
  double size_m = 0.0;                // cells x resolution: explore_lite's frontier size
  double straight_distance_m = -1.0;  // robot to candidate, straight line
  double path_distance_m = -1.0;      // geometric length of the cheapest costmap path; -1 unreachable
  int unknown_cells = 0;              // distinct unknown cells 4-adjacent to the frontier's cells
  // Unknown cells 4-connected to those, counted up to kPocketCap: a small count is an enclosed pocket
  // (a cell missing from a mapped wall), the cap an opening into unseen space.
  int unknown_pocket_cells = 0;
  double clearance_m = 0.0;           // largest obstacle distance among the frontier's cells (capped as clearanceAt)
  bool footprint_reachable = true;    // FootprintReach::touches one of its cells
  double visible_unknown_m2 = -1.0;   // unknown area visible from the candidate; negative = not computed
};

constexpr int kPocketCap = 400;  // cells (4 m^2 at 0.1 m): larger pockets are all "open"

// Where the robot's disc can go from `start` through known free space: free cells whose clearance
// exceeds `robot_radius` (measured to the obstacle cell's edge, as the planner's inscribed test), or
// within `escape_radius` of the start (a SLAM correction may put the robot next to a wall, the
// planner's start_escape_radius), connected 8-way without corner cutting. A free cell is touched when
// its centre lies within robot_radius + half a cell of such a centre: the disc covers it. A cell
// seen through a gap narrower than the disc is not touched, even right behind a thin wall.
class FootprintReach {
 public:
  FootprintReach(const GridMap& grid, const Cell& start, double robot_radius, double escape_radius = 0.3);
  bool standable(const Cell& c) const;  // the disc's centre can get to c
  bool touches(const Cell& c) const;    // the disc covers c
  // The disc got nowhere beyond escape_radius of the start: the map says the robot cannot move from
  // where it stands, which it contradicts by standing there (it drove in through a passage the map
  // shows narrower than the disc); a reachability test from here would wrongly drop every frontier.
  bool confined() const { return confined_; }

 private:
  int width_ = 0, height_ = 0;
  std::vector<uint8_t> centre_, edge_;
  bool confined_ = true;
};

// Properties of every frontier (same order). `visible` receives the candidate's visible unknown
// area when given (one ray-cast view, rays stop at occupied cells and pass unknown ones).
std::vector<FrontierProperties> describeFrontiers(const GridMap& grid, const Cell& robot,
                                                  const std::vector<Frontier>& frontiers,
                                                  const PathDistanceField& distances, const FootprintReach& reach,
                                                  bool with_visible_area, double laser_range);

// Unknown cells 4-adjacent to `cells`, and the 4-connected unknown region they belong to, up to `cap`.
void unknownBehind(const GridMap& grid, const std::vector<Cell>& cells, int cap, int* adjacent, int* pocket);

}  // namespace partial_map
