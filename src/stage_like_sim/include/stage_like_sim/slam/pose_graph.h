// SE(2) pose graph and its least-squares optimisation (Grisetti et al., "A tutorial on
// graph-based SLAM", 2010; Konolige et al., "Efficient sparse pose adjustment for 2D mapping",
// IROS 2010): one node per keyframe pose, one edge per relative-pose measurement (scan matching
// between consecutive keyframes, loop closures) with its information matrix. The optimiser is
// Levenberg-Marquardt on the sparse normal equations (Eigen's simplicial LDLT with an AMD
// ordering), node 0 held fixed (the gauge). Edges marked robust (loop closures) get a Huber
// kernel, and after convergence the robust edges that still disagree with the rest of the graph
// (chi² above a gate) are switched off one at a time and the graph is re-solved: a false loop
// closure is a gross outlier that the chain of odometry edges cannot explain.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "stage_like_sim/geometry/pose2d.h"

namespace stage_like_sim {
namespace slam {

struct PoseGraphEdge {
  int from = 0;
  int to = 0;
  Pose2D measurement;  // the pose of `to` in the frame of `from`
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();  // inverse covariance of (x, y, yaw)
  bool robust = false;   // Huber kernel + outlier gate (loop closures)
  bool enabled = true;   // false: switched off as an outlier, ignored
  bool confirming = false;  // a loop constraint that only agreed with the map (pose_graph_compaction.h)
};

struct PoseGraphOptions {
  int max_iterations = 30;
  double huber_delta = 3.0;     // Huber threshold on the Mahalanobis distance sqrt(chi²) [sigmas]
  double outlier_chi2 = 25.0;   // robust edges above this chi² after convergence are outliers
  int max_outlier_rounds = 3;   // edges switched off per optimisation at most
  double converged_step = 1e-6; // stop when the largest update of a pose coordinate is below this
};

struct PoseGraphResult {
  int iterations = 0;
  double initial_cost = 0.0;    // robust cost, before and after
  double final_cost = 0.0;
  std::vector<int> disabled;    // edges switched off as outliers by this optimisation
};

// Error of an edge between poses a (from) and b (to): (x, y, yaw) of measurement^-1 (+) a^-1 (+) b.
Eigen::Vector3d edgeError(const Pose2D& a, const Pose2D& b, const Pose2D& measurement);

class PoseGraph {
 public:
  int addNode(const Pose2D& pose);
  int addEdge(const PoseGraphEdge& edge);

  int nodeCount() const { return static_cast<int>(poses_.size()); }
  const std::vector<Pose2D>& poses() const { return poses_; }
  std::vector<Pose2D>& poses() { return poses_; }
  const std::vector<PoseGraphEdge>& edges() const { return edges_; }
  std::vector<PoseGraphEdge>& edges() { return edges_; }

  // Mahalanobis chi² of an edge at the current poses.
  double chi2(const PoseGraphEdge& edge) const;

  // Optimises every node but node 0, in place.
  PoseGraphResult optimize(const PoseGraphOptions& options = PoseGraphOptions());

 private:
  double cost(const std::vector<Pose2D>& poses, double huber) const;
  PoseGraphResult solve(const PoseGraphOptions& options);

  std::vector<Pose2D> poses_;
  std::vector<PoseGraphEdge> edges_;
};

// Information matrix of an odometry-like edge whose standard deviations grow with the motion:
// sigma_xy = xy_base + xy_per_m * distance, sigma_yaw = yaw_base + yaw_per_m * distance + yaw_per_rad * |turn|.
struct MotionNoise {
  double xy_base = 0.01;
  double xy_per_m = 0.05;
  double yaw_base = 0.002;
  double yaw_per_m = 0.01;
  double yaw_per_rad = 0.02;
};
Eigen::Matrix3d motionInformation(const Pose2D& motion, const MotionNoise& noise);

}  // namespace slam
}  // namespace stage_like_sim
