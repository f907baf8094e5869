// Inverse sensor model of a laser scan on the log-odds grid: every cell a beam
// crosses before its endpoint gets a "miss", the endpoint cell of a return gets
// a "hit", and max-range readings only clear (they mark nothing occupied).
// Within one scan a cell is updated at most once and a hit wins over a miss, so
// walls are not eroded by the many beams that graze them in the same scan and
// the cells next to the robot are not over-counted.
#pragma once

#include <vector>

#include "stage_like_sim/slam/laser_scan.h"
#include "stage_like_sim/slam/log_odds_grid.h"
#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/wall_surfels.h"

namespace stage_like_sim {
namespace slam {

struct BeamModel {
  float log_odds_hit = 0.85f;   // p(occupied | hit) = 0.70
  float log_odds_miss = -0.4f;  // p(occupied | miss) = 0.40
};

class BeamUpdater {
 public:
  explicit BeamUpdater(const BeamModel& model = BeamModel()) : model_(model) {}

  // Integrates the points (laser frame) taken from laser_pose (map frame); every return is
  // also added to `surfels` when given. Returns the number of cells updated.
  int integrate(LogOddsGrid& grid, const Pose2D& laser_pose, const std::vector<ScanPoint>& points,
                WallSurfels* surfels = nullptr);

 private:
  BeamModel model_;
  std::vector<unsigned char> marks_;  // per-scan scratch: 0 untouched, 1 miss, 2 hit
};

}  // namespace slam
}  // namespace stage_like_sim
