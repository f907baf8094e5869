#include "stage_like_sim/slam_evaluation/truth_track.h"

#include <algorithm>

namespace stage_like_sim {
namespace slam_evaluation {

void sortByStamp(std::vector<StampedPose>* track) {
  std::sort(track->begin(), track->end(), [](const StampedPose& a, const StampedPose& b) { return a.t < b.t; });
}

bool truthAt(const std::vector<StampedPose>& track, double t, Pose2D* out) {
  if (track.empty() || t < track.front().t || t > track.back().t) return false;
  const auto it =
      std::lower_bound(track.begin(), track.end(), t, [](const StampedPose& s, double v) { return s.t < v; });
  if (it == track.begin()) {
    *out = it->pose;
    return true;
  }
  const StampedPose& b = *it;
  const StampedPose& a = *(it - 1);
  const double w = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
  out->x = a.pose.x + w * (b.pose.x - a.pose.x);
  out->y = a.pose.y + w * (b.pose.y - a.pose.y);
  out->yaw = normalizeAngle(a.pose.yaw + w * normalizeAngle(b.pose.yaw - a.pose.yaw));
  return true;
}

}  // namespace slam_evaluation
}  // namespace stage_like_sim
