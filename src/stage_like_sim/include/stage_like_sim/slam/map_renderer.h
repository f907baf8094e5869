// Renders an occupancy grid and its wall surfels from stored keyframes at given poses: the
// scans are integrated one by one in keyframe order with the same inverse sensor model as the
// incremental front end, so with unchanged poses the result is identical to the grid built
// online (gtest). Used to rebuild the whole map after a loop closure moved the poses, and to
// build the local submap of an old place that a loop closure candidate is matched against.
#pragma once

#include <atomic>
#include <vector>

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/beam_update.h"
#include "stage_like_sim/slam/keyframe.h"
#include "stage_like_sim/slam/log_odds_grid.h"
#include "stage_like_sim/slam/wall_surfels.h"

namespace stage_like_sim {
namespace slam {

struct MapParams {
  double resolution = 0.1;
  float clamp_min = -2.0f;
  float clamp_max = 3.5f;
  BeamModel beam;
};

struct RenderedMap {
  explicit RenderedMap(const MapParams& p)
      : grid(p.resolution, p.clamp_min, p.clamp_max), surfels(p.resolution) {}
  LogOddsGrid grid;
  WallSurfels surfels;
};

// Integrates keyframes[i] at robot pose poses[i] for every i in `indices` (in that order).
// `cancel`, when given and set, stops the rendering early (returns false).
bool renderKeyframes(const std::vector<KeyframePtr>& keyframes, const std::vector<Pose2D>& poses,
                     const std::vector<int>& indices, BeamUpdater* updater, RenderedMap* out,
                     const std::atomic<bool>* cancel = nullptr);

// Integrates one keyframe at a robot pose (also the front end's own integration step).
int integrateKeyframe(const Keyframe& keyframe, const Pose2D& robot_pose, BeamUpdater* updater,
                      LogOddsGrid* grid, WallSurfels* surfels);

}  // namespace slam
}  // namespace stage_like_sim
