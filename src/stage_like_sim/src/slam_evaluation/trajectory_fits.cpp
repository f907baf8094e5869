#include "stage_like_sim/slam_evaluation/trajectory_fits.h"

#include <cstdio>

#include <Eigen/Dense>

namespace stage_like_sim {
namespace slam_evaluation {

std::string affineFitJson(const std::vector<Pose2D>& estimate, const std::vector<Pose2D>& truth) {
  if (estimate.size() < 3) return "null";
  Eigen::MatrixXd X(estimate.size(), 3), T(estimate.size(), 2);
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    X.row(i) << estimate[i].x, estimate[i].y, 1.0;
    T.row(i) << truth[i].x, truth[i].y;
  }
  const Eigen::MatrixXd A = X.colPivHouseholderQr().solve(T);  // 3 x 2
  const Eigen::Matrix2d M = A.topRows<2>().transpose();
  const Eigen::Vector2d sv = Eigen::JacobiSVD<Eigen::Matrix2d>(M).singularValues();
  const Eigen::VectorXd residual = (X * A - T).rowwise().norm();
  char buf[200];
  std::snprintf(buf, sizeof(buf), "{\"scale_max\": %.5f, \"scale_min\": %.5f, \"residual_mean_m\": %.4f, "
                "\"residual_max_m\": %.4f}", sv(0), sv(1), residual.mean(), residual.maxCoeff());
  return buf;
}

std::string rigidFitJson(const RigidFit& fit) {
  if (!fit.valid) return "null";
  char buf[200];
  std::snprintf(buf, sizeof(buf), "{\"x_m\": %.4f, \"y_m\": %.4f, \"yaw_rad\": %.5f, \"residual_mean_m\": %.4f, "
                "\"residual_max_m\": %.4f}", fit.transform.x, fit.transform.y, fit.transform.yaw, fit.residual_mean,
                fit.residual_max);
  return buf;
}

}  // namespace slam_evaluation
}  // namespace stage_like_sim
