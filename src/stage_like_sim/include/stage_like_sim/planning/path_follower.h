// Local controller: follows the global path with a pure-pursuit command and checks every command
// it may send by rolling the disc footprint out along the short-horizon (v, w) arc it produces
// (disc_footprint_check.h). If the preferred command is unsafe it picks the closest safe one from a
// sampled window, as a DWA local planner would; a disc can always turn in place safely.
#pragma once

#include <vector>

#include "stage_like_sim/planning/costmap.h"

namespace stage_like_sim {
namespace planning {

struct FollowerParams {
  double robot_radius = 0.2;       // m
  double max_vel_x = 0.5;          // m/s
  double min_vel_x = 0.05;         // m/s, slowest forward speed worth sending
  double max_vel_theta = 1.0;      // rad/s
  double lookahead = 0.6;          // m along the path, pure-pursuit carrot distance
  double rotate_in_place_angle = 0.8;  // rad: heading errors above this are fixed by turning in place
  double heading_gain = 2.0;       // rad/s per rad of heading error
  double sim_time = 1.5;           // s, horizon of the footprint check (stopping room at full speed)
  double sim_dt = 0.1;             // s between rollout poses
  double approach_distance = 0.5;  // m: slow down linearly within this distance of the path end
  int vx_samples = 5;              // fallback window size
  int vth_samples = 11;
};

struct VelocityCommand {
  double v = 0.0;  // m/s
  double w = 0.0;  // rad/s
};

struct FollowerOutput {
  VelocityCommand cmd;
  bool blocked = false;      // no safe forward motion along the path: ask for a new plan
  std::size_t closest = 0;   // index of the path point the robot is at
};

class PathFollower {
 public:
  explicit PathFollower(FollowerParams params = FollowerParams()) : params_(params) {}

  void setPath(const std::vector<Point2D>& path);
  const std::vector<Point2D>& path() const { return path_; }

  // One control step. Never returns a command whose rollout brings the footprint into (or deeper
  // into) a known obstacle of the costmap.
  FollowerOutput compute(const Pose2D& robot, const Costmap& costmap);

  // Rollout of a constant command from a pose: poses at sim_dt over `duration` seconds.
  std::vector<Pose2D> rollout(const Pose2D& start, const VelocityCommand& cmd, double duration) const;

  // Safe = the footprint's clearance along the rollout stays above the radius, or, when the robot
  // already overlaps an obstacle (map corrected under it), never drops below its current clearance.
  bool isSafe(const Pose2D& robot, const VelocityCommand& cmd, double duration, const Costmap& costmap) const;

  const FollowerParams& params() const { return params_; }

 private:
  double remainingLength(std::size_t from, const Pose2D& robot) const;
  // Distance from the robot's centre to the nearest known obstacle, looked for up to two cells beyond
  // the radius (the footprint checks' cap).
  double clearanceAt(const Pose2D& robot, const Costmap& cm) const;
  // The in-place turn rate when no forward command is safe: for a disc that overlaps an obstacle, towards
  // the heading nearest the carrot direction from which a slow straight run is safe; otherwise, or when
  // there is no such heading, `towards_carrot`.
  double escapeTurn(const Pose2D& robot, double carrot_heading, double towards_carrot, const Costmap& cm) const;

  FollowerParams params_;
  std::vector<Point2D> path_;
  std::size_t closest_ = 0;
};

}  // namespace planning
}  // namespace stage_like_sim
