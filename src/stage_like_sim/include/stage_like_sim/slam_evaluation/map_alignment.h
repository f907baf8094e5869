// How well a SLAM map's walls lie on the true walls: an occupied map cell is aligned when its centre,
// taken into the world frame, is within one (two) map cells of the centre of a ground-truth
// obstacle cell. The one implementation of the rule: slam_replay's report calls it, and the simulator
// serves it as /simulator/map_alignment to the navigator's end-of-run figure and to scripts/evaluate_slam
// (doc/grid_slam.md, "Offline replay"; doc/interfaces.md, Measurements).
#pragma once

#include <cstddef>
#include <string>

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/occupancy_export.h"
#include "stage_like_sim/world/grid_map.h"

namespace stage_like_sim {
namespace slam_evaluation {

struct MapAlignment {
  std::size_t occupied = 0;  // occupied map cells (value 100)
  std::size_t within1 = 0;   // ... within one map cell of a true wall
  std::size_t within2 = 0;   // ... within two
  std::size_t outside = 0;   // ... whose centre is off the truth grid (counted as misaligned)
};

// `map` is in the map frame, which starts at `start` in the world; `fit` moves the map first (the
// identity: the map as it is). Occupied cells off the truth grid count as misaligned.
MapAlignment measureMapAlignment(const slam::OccupancyGridData& map, const GridMap& truth, const Pose2D& start,
                                 const Pose2D& fit = Pose2D{});

// {"occupied_cells", "within_1_cell", "within_2_cells"} with the shares, 0 when nothing is occupied.
std::string mapAlignmentJson(const MapAlignment& a);

}  // namespace slam_evaluation
}  // namespace stage_like_sim
