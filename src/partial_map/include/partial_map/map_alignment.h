// How well the SLAM map's walls lie on the true walls ("the map's alignment with the
// true walls"), measured at the end of every episode like stage_like_sim's evaluate_slam: an
// occupied map cell is aligned when its centre, taken into the world frame, is within one map
// cell of a ground-truth obstacle cell (centre to centre).
// The same definition as stage_like_sim's slam_evaluation::measureMapAlignment (slam_replay's report),
// written again here on purpose: the exploration library and nodes depend on no simulator package (they
// run on any stack that provides /map, move_base and the ground-truth service, doc/interfaces.md), and
// they measure partial_map's own GridMap. Using stage_like_sim's function would make partial_map
// build-depend on the Stage stand-in for thirty lines; a change to the rule has to be made in both.
#pragma once
#include <cstddef>
#include <vector>

#include "partial_map/grid_map.h"

namespace partial_map {

struct MapAlignment {
  std::size_t occupied_cells = 0;
  double within_1_cell = 0.0;   // fraction of occupied map cells within one map cell of a true wall
  double within_2_cells = 0.0;
};

class MapAlignmentMeter {
 public:
  // `truth`: world-frame grid whose occupied cells are the true obstacles; the map frame starts
  // at `start_in_world`.
  MapAlignmentMeter(GridMap truth, const Pose2& start_in_world);
  // Occupied cells off the ground-truth grid count as misaligned.
  MapAlignment measure(const GridMap& map) const;

 private:
  GridMap truth_;
  Pose2 start_;
};

}  // namespace partial_map
