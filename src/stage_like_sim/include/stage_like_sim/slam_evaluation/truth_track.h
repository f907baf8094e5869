// The ground-truth trajectory of a recorded run (/base_pose_ground_truth, world frame), read at the
// stamps SLAM produced its poses at (doc/grid_slam.md, "Offline replay").
#pragma once

#include <vector>

#include "stage_like_sim/geometry/pose2d.h"

namespace stage_like_sim {
namespace slam_evaluation {

struct StampedPose {
  double t = 0.0;  // s
  Pose2D pose;
};

// Sorts by stamp, so that truthAt can search (a bag need not hold its messages in stamp order).
void sortByStamp(std::vector<StampedPose>* track);

// The pose at time t, linearly interpolated between the neighbouring samples of the stamp-sorted
// `track` (yaw along the shorter way round); false outside the recorded span.
bool truthAt(const std::vector<StampedPose>& track, double t, Pose2D* out);

}  // namespace slam_evaluation
}  // namespace stage_like_sim
