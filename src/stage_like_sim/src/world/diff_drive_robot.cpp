// Differential drive with tunnel-free disc collision (see diff_drive_robot.h).
#include "stage_like_sim/world/diff_drive_robot.h"

#include <algorithm>
#include <cmath>

namespace stage_like_sim {
namespace {

double approach(double current, double target, double max_delta) {
  if (max_delta <= 0) return target;
  return current + std::clamp(target - current, -max_delta, max_delta);
}

}  // namespace

Pose2D integrateArc(const Pose2D& p, double v, double w, double h) {
  if (std::fabs(w) < 1e-9) return {p.x + v * h * std::cos(p.yaw), p.y + v * h * std::sin(p.yaw), p.yaw};
  const double th = p.yaw + w * h;
  return {p.x + v / w * (std::sin(th) - std::sin(p.yaw)), p.y - v / w * (std::cos(th) - std::cos(p.yaw)),
          normalizeAngle(th)};
}

DiffDriveRobot::DiffDriveRobot(const DiscCollisionChecker& checker, Pose2D start, DriveLimits limits,
                               double max_substep)
    : checker_(checker), pose_(start), limits_(limits), max_substep_(max_substep) {}

bool DiffDriveRobot::step(double cmd_linear, double cmd_angular, double dt) {
  const double vt = std::clamp(cmd_linear, -limits_.max_linear_speed, limits_.max_linear_speed);
  const double wt = std::clamp(cmd_angular, -limits_.max_angular_speed, limits_.max_angular_speed);
  v_ = approach(v_, vt, limits_.max_linear_accel * dt);
  w_ = approach(w_, wt, limits_.max_angular_accel * dt);
  stalled_ = false;
  const int n = std::max(1, static_cast<int>(std::ceil(std::max(std::fabs(v_) * dt / max_substep_,
                                                                std::fabs(w_) * dt / 0.1))));
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    const Pose2D next = integrateArc(pose_, v_, w_, h);
    if (!checker_.collides(next.x, next.y)) {
      pose_ = next;
      continue;
    }
    // Contact: bisect the sub-step for the last free position, keep the rotation.
    double lo = 0.0, hi = h;
    for (int k = 0; k < 20; ++k) {
      const double mid = 0.5 * (lo + hi);
      const Pose2D p = integrateArc(pose_, v_, w_, mid);
      (checker_.collides(p.x, p.y) ? hi : lo) = mid;
    }
    const Pose2D contact = integrateArc(pose_, v_, w_, lo);
    pose_ = {contact.x, contact.y, normalizeAngle(pose_.yaw + w_ * (dt - i * h))};
    v_ = 0.0;
    stalled_ = true;
    break;
  }
  return stalled_;
}

}  // namespace stage_like_sim
