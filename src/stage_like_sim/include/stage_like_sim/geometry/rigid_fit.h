// The rigid transform (rotation and translation, no scale) that best takes one set of planar
// points onto another in the least-squares sense: the closed form of Horn (1987) / Umeyama (1991)
// in 2-D. SLAM evaluation uses it to tell a map's internal inconsistency (the residual) from the
// gauge error every SLAM has, a rotation and offset of the whole estimate fixed early in the run
// (the "aligned" ATE of trajectory benchmarks, e.g. evo_ape --align).
#pragma once

#include <vector>

#include "stage_like_sim/geometry/pose2d.h"

namespace stage_like_sim {

struct RigidFit {
  Pose2D transform;            // applied to a `from` point it gives the matching `to` point
  double residual_mean = 0.0;  // distances |transform(from_i) - to_i| after the fit [m]
  double residual_max = 0.0;
  bool valid = false;          // false: fewer than two points, or sizes differ
};

// Least-squares fit over the pairs (from[i], to[i]).
RigidFit fitRigidTransform(const std::vector<Point2D>& from, const std::vector<Point2D>& to);

}  // namespace stage_like_sim
