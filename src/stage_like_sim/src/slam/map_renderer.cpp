#include "stage_like_sim/slam/map_renderer.h"

namespace stage_like_sim {
namespace slam {

std::vector<ScanPoint> keyframePoints(const Keyframe& keyframe) {
  return keyframe.scan ? scanToPoints(*keyframe.scan, keyframe.max_usable_range) : std::vector<ScanPoint>();
}

int integrateKeyframe(const Keyframe& keyframe, const Pose2D& robot_pose, BeamUpdater* updater,
                      LogOddsGrid* grid, WallSurfels* surfels) {
  return updater->integrate(*grid, compose(robot_pose, keyframe.laser), keyframePoints(keyframe), surfels);
}

bool renderKeyframes(const std::vector<KeyframePtr>& keyframes, const std::vector<Pose2D>& poses,
                     const std::vector<int>& indices, BeamUpdater* updater, RenderedMap* out,
                     const std::atomic<bool>* cancel) {
  for (int i : indices) {
    if (cancel && cancel->load(std::memory_order_relaxed)) return false;
    if (i < 0 || i >= static_cast<int>(keyframes.size()) || i >= static_cast<int>(poses.size()) || !keyframes[i])
      continue;
    integrateKeyframe(*keyframes[i], poses[i], updater, &out->grid, &out->surfels);
  }
  return true;
}

}  // namespace slam
}  // namespace stage_like_sim
