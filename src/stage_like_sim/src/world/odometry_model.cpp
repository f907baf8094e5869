// Odometry drift (see odometry_model.h).
#include "stage_like_sim/world/odometry_model.h"

#include <cmath>

namespace stage_like_sim {

OdometryModel::OdometryModel(const OdometryNoise& noise, std::mt19937_64& rng) : noise_(noise), rng_(rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  bias_x_ = u(rng_) * noise_.error_x;
  bias_y_ = u(rng_) * noise_.error_y;
  bias_yaw_ = u(rng_) * noise_.error_yaw;
}

const Pose2D& OdometryModel::update(const Pose2D& before, const Pose2D& after) {
  const Pose2D d = between(before, after);  // true increment in the robot frame
  const double trans = std::hypot(d.x, d.y), rot = std::fabs(d.yaw);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double st = noise_.sigma_trans * std::sqrt(trans), sr = noise_.sigma_rot * std::sqrt(trans + rot);
  Pose2D noisy;
  // Stage: the odometric velocity is the true one times (1 + error) per axis; the
  // lateral error slips sideways in proportion to forward motion.
  noisy.x = d.x * (1.0 + bias_x_) + (st > 0 ? st * n01(rng_) : 0.0);
  noisy.y = d.y + d.x * bias_y_ + (st > 0 ? st * n01(rng_) : 0.0);
  noisy.yaw = d.yaw * (1.0 + bias_yaw_) + (sr > 0 ? sr * n01(rng_) : 0.0);
  odom_ = compose(odom_, noisy);
  return odom_;
}

}  // namespace stage_like_sim
