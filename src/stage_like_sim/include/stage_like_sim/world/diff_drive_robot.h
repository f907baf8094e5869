// Differential-drive kinematics with velocity/acceleration limits and
// tunnel-free collision for a disc footprint. Motion is integrated on exact
// arcs in sub-steps no longer than min(resolution, radius)/2: between two
// collision-free discs that close, the swept stadium bulges out by less than
// r - sqrt(r^2 - s^2/4) (< 0.1 mm for r = 0.2 m, s = 1 cm), far less than a
// cell, so no obstacle cell can hide between sub-steps; whatever the speed or
// time step, the robot cannot cross a one-cell wall. On contact the
// translation stops at the last free pose (refined by bisection) and the step
// reports a stall; rotation of a centred disc never collides.
#pragma once

#include "stage_like_sim/world/disc_collision.h"
#include "stage_like_sim/geometry/pose2d.h"

namespace stage_like_sim {

struct DriveLimits {
  double max_linear_speed = 1.0;    // m/s
  double max_angular_speed = M_PI / 2;  // rad/s
  double max_linear_accel = 1.0;    // m/s^2 (<= 0: unlimited)
  double max_angular_accel = M_PI;  // rad/s^2 (<= 0: unlimited)
};

class DiffDriveRobot {
 public:
  DiffDriveRobot(const DiscCollisionChecker& checker, Pose2D start, DriveLimits limits, double max_substep);

  // Advances by dt towards the commanded velocities; returns true on a stall.
  bool step(double cmd_linear, double cmd_angular, double dt);

  const Pose2D& pose() const { return pose_; }
  double linearVelocity() const { return v_; }
  double angularVelocity() const { return w_; }
  bool stalled() const { return stalled_; }

 private:
  const DiscCollisionChecker& checker_;
  Pose2D pose_;
  DriveLimits limits_;
  double max_substep_;
  double v_ = 0.0, w_ = 0.0;
  bool stalled_ = false;
};

// Pose after moving at (v, w) for time h on an exact arc.
Pose2D integrateArc(const Pose2D& p, double v, double w, double h);

}  // namespace stage_like_sim
