// Planar rigid-body poses (x, y, yaw) and their composition, the algebra every
// SLAM step uses: map->odom = pose_in_map (+) inverse(pose_in_odom).
#pragma once

namespace stage_like_sim {
namespace slam {

struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // yaw [rad], REP 103 (counter-clockwise from +x)
};

// Wraps an angle to (-pi, pi].
double normalizeAngle(double angle);

// a (+) b: the pose b, expressed in a's frame, expressed in a's parent frame.
Pose2D compose(const Pose2D& a, const Pose2D& b);

// The pose of the parent frame seen from p.
Pose2D inverse(const Pose2D& p);

// inverse(from) (+) to: the motion that takes `from` to `to`, in `from`'s frame.
Pose2D between(const Pose2D& from, const Pose2D& to);

// Applies p to a point given in p's frame.
void transformPoint(const Pose2D& p, double x, double y, double* out_x, double* out_y);

}  // namespace slam
}  // namespace stage_like_sim
