// slam_replay's evaluation of one replayed run and its JSON report (doc/grid_slam.md, "Offline replay"):
// the pose error online (gathered by the caller at every processed scan) and over the final keyframe
// trajectory (after every loop closure), the affine and rigid fits of that trajectory, odometry's error,
// the loop closure counters and the final map's alignment with the true walls, as it is and after the
// rigid fit. The caller reads the bag and runs the SLAM; everything measured from there on is here.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/grid_slam.h"
#include "stage_like_sim/slam/occupancy_export.h"
#include "stage_like_sim/slam_evaluation/pose_error_stats.h"
#include "stage_like_sim/slam_evaluation/truth_track.h"
#include "stage_like_sim/world/grid_map.h"

namespace stage_like_sim {
namespace slam_evaluation {

// The keyframes that fall within the recorded ground truth, with their true poses in the map frame.
struct FinalTrajectory {
  std::vector<double> stamps;
  std::vector<Pose2D> estimate;
  std::vector<Pose2D> truth;
};

// Keyframe i is at stamps[i] with the optimised pose poses[i] (the shorter of the two lengths counts);
// `world_to_map` takes the world-frame truth into the map frame.
FinalTrajectory matchKeyframes(const std::vector<double>& stamps, const std::vector<Pose2D>& poses,
                               const std::vector<StampedPose>& truth, const Pose2D& world_to_map);

struct ReplayRun {
  std::string bag;
  long long scans = 0;                   // scan messages read
  long long scans_without_odometry = 0;  // ... dropped for want of odom -> base_link at their stamp
  long long processed = 0, matched = 0;  // the SLAM's counters
  double wall_s = 0.0;                   // replay wall time
  double front_end_ms_mean = 0.0;
  PoseErrorStats online;    // the SLAM's pose at every processed scan
  PoseErrorStats odometry;  // odometry at the same scans
  FinalTrajectory final_trajectory;
  std::optional<slam::LoopClosureStats> loop;  // empty: loop closure was off
  std::size_t keyframes = 0;
};

// The report: one JSON object, its keys on lines of their own, ending in a newline. The map alignment
// keys are there only when `truth` is given (non-empty) and the map is not empty.
std::string replayReportJson(const ReplayRun& run, const slam::OccupancyGridData& map, const GridMap* truth,
                             const Pose2D& start);

}  // namespace slam_evaluation
}  // namespace stage_like_sim
