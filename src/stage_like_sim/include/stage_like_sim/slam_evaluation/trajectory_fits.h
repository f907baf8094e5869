// What a SLAM trajectory's error is made of, from fits of the estimated keyframe positions onto the
// true ones (doc/grid_slam.md, "Offline replay"): the rigid fit separates the gauge error (a rotation and
// offset of the whole estimate) from the map's internal inconsistency; the affine fit also takes out
// scale and shear.
#pragma once

#include <string>
#include <vector>

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/geometry/rigid_fit.h"

namespace stage_like_sim {
namespace slam_evaluation {

// The least-squares affine map from `estimate` onto `truth` (same length): {"scale_max", "scale_min"}
// (its singular values: 1.004 = the estimate is 0.4 % too short along that axis), {"residual_mean_m",
// "residual_max_m"} (the error left once scale, shear and the global rotation and offset are out);
// "null" with fewer than three poses.
std::string affineFitJson(const std::vector<Pose2D>& estimate, const std::vector<Pose2D>& truth);

// {"x_m", "y_m", "yaw_rad", "residual_mean_m", "residual_max_m"}; "null" when the fit is not valid.
std::string rigidFitJson(const RigidFit& fit);

}  // namespace slam_evaluation
}  // namespace stage_like_sim
