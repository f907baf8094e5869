// Odometry with drift: the true motion of each step, expressed in the robot
// frame, is corrupted by (1) Stage's odom_error model, a constant slip bias per
// axis drawn once, uniform in [-e, e] (Stage's model_position.cc), and (2) a
// zero-mean Gaussian random walk whose variance grows with the distance
// travelled and the angle turned. Integrating the noisy increments gives the
// pose in the odom frame (which starts at the robot's start pose).
#pragma once

#include <random>

#include "stage_like_sim/geometry/pose2d.h"

namespace stage_like_sim {

struct OdometryNoise {
  double error_x = 0.01, error_y = 0.01, error_yaw = 0.02;  // Stage odom_error fractions
  double sigma_trans = 0.005;  // m per sqrt(m) travelled
  double sigma_rot = 0.005;    // rad per sqrt(m travelled + rad turned)
};

class OdometryModel {
 public:
  OdometryModel(const OdometryNoise& noise, std::mt19937_64& rng);
  // Feed the true poses before and after a step; returns the new odom-frame pose.
  const Pose2D& update(const Pose2D& true_before, const Pose2D& true_after);
  const Pose2D& pose() const { return odom_; }
  double biasX() const { return bias_x_; }
  double biasY() const { return bias_y_; }
  double biasYaw() const { return bias_yaw_; }

 private:
  OdometryNoise noise_;
  std::mt19937_64& rng_;
  double bias_x_, bias_y_, bias_yaw_;
  Pose2D odom_;
};

}  // namespace stage_like_sim
