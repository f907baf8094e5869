// Planar points and rigid-body poses (x, y, yaw; REP 103: metres, radians, counter-clockwise yaw)
// and their algebra, shared by the simulator, grid_slam and the planner. compose is Stage's
// pose_sum (stage.cc); every SLAM step uses it too: map->odom = pose_in_map (+) inverse(pose_in_odom).
#pragma once

namespace stage_like_sim {

struct Point2D {
  double x = 0.0;
  double y = 0.0;
};

struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

// Wraps an angle to (-pi, pi], exactly (std::remainder rounds nothing).
double normalizeAngle(double angle);

// a (+) b: the pose b, expressed in a's frame, expressed in a's parent frame.
Pose2D compose(const Pose2D& a, const Pose2D& b);

// The pose of the parent frame seen from p.
Pose2D inverse(const Pose2D& p);

// inverse(from) (+) to: the pose `to` expressed in the frame `from` (the motion that takes
// `from` to `to`, in `from`'s frame).
Pose2D between(const Pose2D& from, const Pose2D& to);

// Applies p to a point given in p's frame.
Point2D transformPoint(const Pose2D& p, const Point2D& q);

}  // namespace stage_like_sim
