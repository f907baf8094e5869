#include "stage_like_sim/slam/grid_slam.h"

#include <algorithm>
#include <chrono>

namespace stage_like_sim {
namespace slam {

GridSlam::GridSlam(const GridSlamParams& params)
    : params_(params),
      grid_(params.resolution, params.clamp_min, params.clamp_max),
      surfels_(params.resolution),
      updater_(params.beam),
      matcher_(params.matcher),
      gate_(params.linear_update, params.angular_update, params.temporal_update) {}

SlamUpdate GridSlam::addScan(const LaserScan2D& scan, const Pose2D& odom, double stamp) {
  SlamUpdate update;
  ++received_;
  update.prediction = robotPose(odom);
  update.pose = update.prediction;
  if (!gate_.shouldProcess(odom, stamp)) return update;

  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<ScanPoint> points = scanToPoints(scan, params_.max_usable_range);
  if (points.empty()) return update;  // nothing usable: wait for the next scan, keep accumulating motion

  if (processed_ > 0) {
    // Endpoints in the robot frame, for matching the robot (not the laser) pose.
    std::vector<ScanPoint> in_base(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      in_base[i] = points[i];
      const Point2D b = transformPoint(laser_pose_, {points[i].x, points[i].y});
      in_base[i].x = b.x;
      in_base[i].y = b.y;
    }
    update.match = matcher_.match(grid_, &surfels_, in_base, update.prediction);
    if (update.match.accepted) {
      update.matched = true;
      update.pose = update.match.pose;
      ++matched_;
    }
  }

  update.cells_updated = updater_.integrate(grid_, compose(update.pose, laser_pose_), points, &surfels_);
  map_to_odom_ = compose(update.pose, inverse(odom));
  gate_.markProcessed(stamp);
  update.processed = true;
  ++processed_;

  update.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  total_seconds_ += update.seconds;
  max_seconds_ = std::max(max_seconds_, update.seconds);
  return update;
}

}  // namespace slam
}  // namespace stage_like_sim
