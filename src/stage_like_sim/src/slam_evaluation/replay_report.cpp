#include "stage_like_sim/slam_evaluation/replay_report.h"

#include <sstream>

#include "stage_like_sim/geometry/rigid_fit.h"
#include "stage_like_sim/slam_evaluation/map_alignment.h"
#include "stage_like_sim/slam_evaluation/trajectory_fits.h"

namespace stage_like_sim {
namespace slam_evaluation {

FinalTrajectory matchKeyframes(const std::vector<double>& stamps, const std::vector<Pose2D>& poses,
                               const std::vector<StampedPose>& truth, const Pose2D& world_to_map) {
  FinalTrajectory out;
  for (std::size_t i = 0; i < stamps.size() && i < poses.size(); ++i) {
    Pose2D t;
    if (!truthAt(truth, stamps[i], &t)) continue;
    out.stamps.push_back(stamps[i]);
    out.estimate.push_back(poses[i]);
    out.truth.push_back(compose(world_to_map, t));
  }
  return out;
}

std::string replayReportJson(const ReplayRun& run, const slam::OccupancyGridData& map, const GridMap* truth,
                             const Pose2D& start) {
  const FinalTrajectory& f = run.final_trajectory;
  PoseErrorStats final_error;
  std::vector<Point2D> estimate_xy, truth_xy;
  for (std::size_t i = 0; i < f.estimate.size(); ++i) {
    final_error.add(f.estimate[i], f.truth[i]);
    estimate_xy.push_back({f.estimate[i].x, f.estimate[i].y});
    truth_xy.push_back({f.truth[i].x, f.truth[i].y});
  }
  const RigidFit rigid = fitRigidTransform(estimate_xy, truth_xy);
  std::ostringstream json;
  json << "{\"bag\": \"" << run.bag << "\", \"scans\": " << run.scans
       << ", \"scans_without_odometry\": " << run.scans_without_odometry << ", \"processed\": " << run.processed
       << ", \"matched\": " << run.matched << ", \"wall_s\": " << run.wall_s
       << ", \"front_end_ms_mean\": " << run.front_end_ms_mean
       << ",\n \"pose_error_online\": " << run.online.json() << ",\n \"pose_error_final_trajectory\": "
       << (final_error.n ? final_error.json() : std::string("null"))
       << ",\n \"final_trajectory_affine_fit\": " << affineFitJson(f.estimate, f.truth)
       << ",\n \"final_trajectory_rigid_fit\": " << rigidFitJson(rigid)
       << ",\n \"odometry_error\": " << run.odometry.json();
  if (run.loop) {
    const slam::LoopClosureStats& s = *run.loop;
    json << ",\n \"loop_closure\": {\"keyframes\": " << run.keyframes << ", \"attempts\": " << s.attempts
         << ", \"accepted\": " << s.accepted << ", \"applied\": " << s.applied << ", \"constraints_only\": "
         << s.constraints_only << ", \"unverified\": " << s.unverified << ", \"rejected_by_graph\": "
         << s.rejected_by_graph << ", \"disabled_edges\": " << s.disabled_edges << "}";
  }
  if (truth && !truth->cells().empty() && map.width > 0) {
    json << ",\n \"map_alignment\": " << mapAlignmentJson(measureMapAlignment(map, *truth, start));
    // The same after the rigid fit of the trajectory: the map's own consistency, without the
    // rotation and offset of the whole map that every SLAM fixes early in the run (its gauge).
    if (rigid.valid)
      json << ",\n \"map_alignment_after_rigid_fit\": "
           << mapAlignmentJson(measureMapAlignment(map, *truth, start, rigid.transform));
  }
  json << "}\n";
  return json.str();
}

}  // namespace slam_evaluation
}  // namespace stage_like_sim
