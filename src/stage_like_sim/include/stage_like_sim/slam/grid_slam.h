// The grid SLAM pipeline (the gmapping stand-in of thesis §5.2.1, with a single
// map hypothesis instead of a particle filter): for each scan that passes the
// motion gate, predict the robot pose from odometry and the last correction,
// correct it by scan-to-map matching, integrate the scan at the corrected pose,
// and update the map -> odom transform that carries the correction.
// ROS-free: the node feeds it scans and odometry poses.
#pragma once

#include <cstdint>

#include "stage_like_sim/slam/beam_update.h"
#include "stage_like_sim/slam/correlative_scan_matcher.h"
#include "stage_like_sim/slam/laser_scan.h"
#include "stage_like_sim/slam/log_odds_grid.h"
#include "stage_like_sim/slam/motion_gate.h"
#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/wall_surfels.h"

namespace stage_like_sim {
namespace slam {

struct GridSlamParams {
  double resolution = 0.1;       // [m/cell]
  double linear_update = 0.2;    // process a scan after this much travel [m]
  double angular_update = 0.2;   // ... or this much rotation [rad]
  double temporal_update = -1.0; // ... or this many seconds (<= 0: never)
  double max_usable_range = 0.0; // returns beyond this only clear space [m]; 0 = the sensor's range_max
  float clamp_min = -2.0f;       // log-odds clamping (p = 0.12 .. 0.97)
  float clamp_max = 3.5f;
  BeamModel beam;
  ScanMatcherParams matcher;
};

struct SlamUpdate {
  bool processed = false;  // false: motion gate closed, nothing changed
  bool matched = false;    // scan matching was accepted (else the odometry prediction was kept)
  ScanMatch match;
  Pose2D prediction;       // odometry-based prediction of the robot pose in the map
  Pose2D pose;             // the robot pose used for integration (map frame)
  int cells_updated = 0;
  double seconds = 0.0;    // wall time spent on this scan (matching + integration)
};

class GridSlam {
 public:
  explicit GridSlam(const GridSlamParams& params = GridSlamParams());

  // Pose of the laser in the robot (base_link) frame.
  void setLaserPose(const Pose2D& base_to_laser) { laser_pose_ = base_to_laser; }
  const Pose2D& laserPose() const { return laser_pose_; }

  // odom: base_link in the odom frame at the scan's time; stamp [s].
  SlamUpdate addScan(const LaserScan2D& scan, const Pose2D& odom, double stamp);

  // The correction of odometry: map -> odom. Identity until the first correction,
  // because map and odom both start at the robot's start pose.
  const Pose2D& mapToOdom() const { return map_to_odom_; }
  // Robot pose in the map frame for an odometry pose.
  Pose2D robotPose(const Pose2D& odom) const { return compose(map_to_odom_, odom); }

  const LogOddsGrid& grid() const { return grid_; }
  const WallSurfels& surfels() const { return surfels_; }
  const GridSlamParams& params() const { return params_; }

  // Statistics over the processed scans.
  long long processedScans() const { return processed_; }
  long long matchedScans() const { return matched_; }
  long long receivedScans() const { return received_; }
  double totalSeconds() const { return total_seconds_; }
  double maxSeconds() const { return max_seconds_; }

 private:
  GridSlamParams params_;
  LogOddsGrid grid_;
  WallSurfels surfels_;
  BeamUpdater updater_;
  CorrelativeScanMatcher matcher_;
  MotionGate gate_;
  Pose2D laser_pose_;
  Pose2D map_to_odom_;
  long long processed_ = 0;
  long long matched_ = 0;
  long long received_ = 0;
  double total_seconds_ = 0.0;
  double max_seconds_ = 0.0;
};

}  // namespace slam
}  // namespace stage_like_sim
