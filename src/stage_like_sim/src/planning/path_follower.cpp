#include "stage_like_sim/planning/path_follower.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stage_like_sim/planning/disc_footprint_check.h"

namespace stage_like_sim {
namespace planning {

void PathFollower::setPath(const std::vector<Point2D>& path) {
  path_ = path;
  closest_ = 0;
}

std::vector<Pose2D> PathFollower::rollout(const Pose2D& start, const VelocityCommand& cmd, double duration) const {
  std::vector<Pose2D> poses{start};
  const int steps = std::max(1, static_cast<int>(std::ceil(duration / params_.sim_dt - 1e-9)));
  const double dt = duration / steps;
  Pose2D p = start;
  for (int i = 0; i < steps; ++i) {
    // Exact unicycle integration over dt (arc), so the sagitta bound in the check is the true one.
    if (std::abs(cmd.w) < 1e-9) {
      p.x += cmd.v * dt * std::cos(p.yaw);
      p.y += cmd.v * dt * std::sin(p.yaw);
    } else {
      const double r = cmd.v / cmd.w, nyaw = p.yaw + cmd.w * dt;
      p.x += r * (std::sin(nyaw) - std::sin(p.yaw));
      p.y -= r * (std::cos(nyaw) - std::cos(p.yaw));
      p.yaw = nyaw;
    }
    poses.push_back(p);
  }
  return poses;
}

bool PathFollower::isSafe(const Pose2D& robot, const VelocityCommand& cmd, double duration,
                          const Costmap& cm) const {
  if (cmd.v == 0.0) return true;  // a disc turning in place covers no new ground
  const double r = params_.robot_radius;
  const std::vector<Pose2D> poses = rollout(robot, cmd, duration);
  if (!trajectoryCollides(cm, poses, r)) return true;
  const double cap = r + 2.0 * cm.geometry.resolution;
  const double now = clearanceAt(robot, cm);
  if (now > r) return false;
  // Already overlapping (map corrected under the robot): only motions that get no closer anywhere
  // along the rollout and end farther away.
  const Pose2D& end = poses.back();
  const double end_clearance = segmentClearance(cm, {end.x, end.y}, {end.x, end.y}, cap);
  return trajectoryClearance(cm, poses, cap) >= now - 1e-9 && end_clearance > now;
}

double PathFollower::clearanceAt(const Pose2D& robot, const Costmap& cm) const {
  return segmentClearance(cm, {robot.x, robot.y}, {robot.x, robot.y},
                          params_.robot_radius + 2.0 * cm.geometry.resolution);
}

double PathFollower::remainingLength(std::size_t from, const Pose2D& robot) const {
  if (path_.empty()) return 0.0;
  double len = std::hypot(path_[from].x - robot.x, path_[from].y - robot.y);
  for (std::size_t i = from + 1; i < path_.size(); ++i)
    len += std::hypot(path_[i].x - path_[i - 1].x, path_[i].y - path_[i - 1].y);
  return len;
}

FollowerOutput PathFollower::compute(const Pose2D& robot, const Costmap& cm) {
  FollowerOutput out;
  if (path_.empty()) return out;

  // Closest path point, searched forward from the last one (a window keeps loops in the path from
  // snapping the robot back to an earlier pass).
  const std::size_t window_end = std::min(path_.size(), closest_ + 60);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = closest_; i < window_end; ++i) {
    const double d = std::hypot(path_[i].x - robot.x, path_[i].y - robot.y);
    if (d < best) {
      best = d;
      closest_ = i;
    }
  }
  out.closest = closest_;

  // Carrot: first point at least `lookahead` along the path beyond the closest one.
  std::size_t carrot = closest_;
  double along = 0.0;
  while (carrot + 1 < path_.size() && along < params_.lookahead) {
    along += std::hypot(path_[carrot + 1].x - path_[carrot].x, path_[carrot + 1].y - path_[carrot].y);
    ++carrot;
  }
  const Point2D target = path_[carrot];
  const double remaining = remainingLength(closest_, robot);
  const double heading_error = normalizeAngle(std::atan2(target.y - robot.y, target.x - robot.x) - robot.yaw);

  VelocityCommand want;
  want.w = std::clamp(params_.heading_gain * heading_error, -params_.max_vel_theta, params_.max_vel_theta);
  if (std::abs(heading_error) <= params_.rotate_in_place_angle) {
    const double slow = std::clamp(remaining / params_.approach_distance, 0.2, 1.0);
    want.v = std::max(params_.min_vel_x, params_.max_vel_x * slow * std::cos(heading_error));
  }

  // Check no further than the path goes (plus the footprint), so a goal close to a wall does not
  // make the straight run-out beyond it look like a collision.
  auto horizon = [&](const VelocityCommand& c) {
    if (c.v <= 0.0) return params_.sim_dt;
    return std::clamp((remaining + params_.robot_radius) / c.v, params_.sim_dt, params_.sim_time);
  };

  if (want.v == 0.0 || isSafe(robot, want, horizon(want), cm)) {
    out.cmd = want;
    return out;
  }

  // Fallback window: the safe forward command nearest the wanted one.
  double best_score = std::numeric_limits<double>::infinity();
  bool found = false;
  for (int i = 0; i < params_.vx_samples; ++i) {
    const double v = params_.min_vel_x + (want.v - params_.min_vel_x) * i / std::max(1, params_.vx_samples - 1);
    for (int j = 0; j < params_.vth_samples; ++j) {
      const double w = -params_.max_vel_theta + 2.0 * params_.max_vel_theta * j / std::max(1, params_.vth_samples - 1);
      const VelocityCommand c{v, w};
      if (!isSafe(robot, c, horizon(c), cm)) continue;
      const Pose2D end = rollout(robot, c, params_.sim_dt * 5).back();
      const double score = std::hypot(end.x - target.x, end.y - target.y) + 0.1 * std::abs(w - want.w);
      if (score < best_score) {
        best_score = score;
        out.cmd = c;
        found = true;
      }
    }
  }
  if (!found) {
    // Turning in place never moves a disc. Aiming at the carrot lets a replanned path be taken up, but a
    // disc that a map correction left overlapping a corner may face the carrot with every forward arc
    // starting towards the corner, and then stand there for good: such a disc turns to a heading it can
    // leave by.
    out.cmd = {0.0, escapeTurn(robot, robot.yaw + heading_error, want.w, cm)};
    out.blocked = true;
  }
  return out;
}

double PathFollower::escapeTurn(const Pose2D& robot, double carrot_heading, double towards_carrot,
                                const Costmap& cm) const {
  // Only a disc that already overlaps an obstacle can be held for good: any other is freed by the replan
  // that `blocked` asks for, so its turn stays the plain one.
  if (clearanceAt(robot, cm) > params_.robot_radius) return towards_carrot;
  const VelocityCommand straight{params_.min_vel_x, 0.0};
  const double horizon = params_.sim_time;
  if (isSafe(robot, straight, horizon, cm)) return towards_carrot;  // it can leave as it faces
  // Headings every 10 degrees, nearest to the carrot direction first.
  constexpr int kSteps = 36;
  for (int k = 0; k <= kSteps / 2; ++k)
    for (int sign : {1, -1}) {
      if ((k == 0 || k == kSteps / 2) && sign < 0) continue;  // straight ahead and behind once
      const double heading = normalizeAngle(carrot_heading + sign * k * 2.0 * M_PI / kSteps);
      if (!isSafe({robot.x, robot.y, heading}, straight, horizon, cm)) continue;
      const double err = normalizeAngle(heading - robot.yaw);
      if (std::abs(err) < 1e-3) return towards_carrot;
      const double wmax = params_.max_vel_theta;
      return std::copysign(std::max(std::min(std::abs(params_.heading_gain * err), wmax), 0.3 * wmax), err);
    }
  return towards_carrot;
}

}  // namespace planning
}  // namespace stage_like_sim
