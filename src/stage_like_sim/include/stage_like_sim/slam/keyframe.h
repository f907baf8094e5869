// A keyframe: one integrated scan as it was received (ranges, not endpoints: 4 bytes per
// beam, ~2 KB a scan, ~35 MB for the ~15 000 scans of a whole env03 exploration), with what
// is needed to integrate it again exactly as it was: the laser's mounting on the robot and
// the usable range. Its pose lives in the pose graph (node i = keyframe i). `scan` is null once
// the keyframe was thinned (LoopClosureParams::thin_*): an older keyframe saw the same view.
#pragma once

#include <memory>
#include <vector>

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/laser_scan.h"

namespace stage_like_sim {
namespace slam {

struct Keyframe {
  std::shared_ptr<const LaserScan2D> scan;
  Pose2D laser;                 // base_link -> laser
  double max_usable_range = 0;  // as GridSlamParams::max_usable_range when it was integrated
  double path = 0.0;            // distance travelled along the estimated trajectory up to here [m]
  double stamp = 0.0;           // [s]
};

// Keyframes are immutable once stored; the loop closure worker shares them with the front end.
using KeyframePtr = std::shared_ptr<const Keyframe>;

// The scan's endpoints in the laser frame (scanToPoints, the same conversion as at integration).
std::vector<ScanPoint> keyframePoints(const Keyframe& keyframe);

}  // namespace slam
}  // namespace stage_like_sim
