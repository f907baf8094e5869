#include "stage_like_sim/slam/pose_graph.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

namespace stage_like_sim {
namespace slam {

namespace {

// Huber's rho on chi² (= squared Mahalanobis distance) and the IRLS weight it implies.
double huberRho(double chi2, double delta) {
  if (delta <= 0.0 || chi2 <= delta * delta) return chi2;
  return 2.0 * delta * std::sqrt(chi2) - delta * delta;
}
double huberWeight(double chi2, double delta) {
  if (delta <= 0.0 || chi2 <= delta * delta) return 1.0;
  return delta / std::sqrt(chi2);
}

}  // namespace

Eigen::Vector3d edgeError(const Pose2D& a, const Pose2D& b, const Pose2D& z) {
  const Pose2D rel = between(a, b);
  const Pose2D e = between(z, rel);
  return Eigen::Vector3d(e.x, e.y, normalizeAngle(e.yaw));
}

Eigen::Matrix3d motionInformation(const Pose2D& motion, const MotionNoise& noise) {
  const double d = std::hypot(motion.x, motion.y), turn = std::abs(normalizeAngle(motion.yaw));
  const double sxy = noise.xy_base + noise.xy_per_m * d;
  const double syaw = noise.yaw_base + noise.yaw_per_m * d + noise.yaw_per_rad * turn;
  Eigen::Matrix3d info = Eigen::Matrix3d::Zero();
  info(0, 0) = info(1, 1) = 1.0 / (sxy * sxy);
  info(2, 2) = 1.0 / (syaw * syaw);
  return info;
}

int PoseGraph::addNode(const Pose2D& pose) {
  poses_.push_back(pose);
  return static_cast<int>(poses_.size()) - 1;
}

int PoseGraph::addEdge(const PoseGraphEdge& edge) {
  edges_.push_back(edge);
  return static_cast<int>(edges_.size()) - 1;
}

double PoseGraph::chi2(const PoseGraphEdge& edge) const {
  const Eigen::Vector3d e = edgeError(poses_[edge.from], poses_[edge.to], edge.measurement);
  return e.dot(edge.information * e);
}

double PoseGraph::cost(const std::vector<Pose2D>& poses, double huber) const {
  double total = 0.0;
  for (const PoseGraphEdge& edge : edges_) {
    if (!edge.enabled) continue;
    const Eigen::Vector3d e = edgeError(poses[edge.from], poses[edge.to], edge.measurement);
    const double c = e.dot(edge.information * e);
    total += edge.robust ? huberRho(c, huber) : c;
  }
  return total;
}

PoseGraphResult PoseGraph::solve(const PoseGraphOptions& options) {
  PoseGraphResult result;
  const int n = nodeCount();
  result.initial_cost = result.final_cost = cost(poses_, options.huber_delta);
  if (n < 2) return result;
  const int dim = 3 * (n - 1);  // node 0 is fixed: variable block of node i is i - 1
  double lambda = 1e-4;
  double current = result.initial_cost;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool analysed = false;
  std::vector<Eigen::Triplet<double>> triplets;

  for (int iter = 0; iter < options.max_iterations; ++iter) {
    // Normal equations H dx = -b of the linearised, IRLS-weighted problem (Grisetti et al. 2010, §IV).
    Eigen::VectorXd b = Eigen::VectorXd::Zero(dim);
    Eigen::VectorXd diag = Eigen::VectorXd::Zero(dim);
    triplets.clear();
    triplets.reserve(edges_.size() * 36 + dim);
    for (const PoseGraphEdge& edge : edges_) {
      if (!edge.enabled || edge.from == edge.to) continue;
      const Pose2D& a = poses_[edge.from];
      const Pose2D& c = poses_[edge.to];
      const Eigen::Vector3d e = edgeError(a, c, edge.measurement);
      double w = 1.0;
      if (edge.robust) w = huberWeight(e.dot(edge.information * e), options.huber_delta);
      // e_xy = Rz^T (Ra^T (tb - ta) - tz), e_yaw = yaw_b - yaw_a - yaw_z.
      const double ca = std::cos(a.yaw), sa = std::sin(a.yaw);
      const double cz = std::cos(edge.measurement.yaw), sz = std::sin(edge.measurement.yaw);
      Eigen::Matrix2d RaT, RzT, dRaT;
      RaT << ca, sa, -sa, ca;
      RzT << cz, sz, -sz, cz;
      dRaT << -sa, ca, -ca, -sa;  // d(Ra^T)/d yaw_a
      const Eigen::Vector2d dt(c.x - a.x, c.y - a.y);
      Eigen::Matrix3d A = Eigen::Matrix3d::Zero(), B = Eigen::Matrix3d::Zero();
      A.block<2, 2>(0, 0) = -RzT * RaT;
      A.block<2, 1>(0, 2) = RzT * dRaT * dt;
      A(2, 2) = -1.0;
      B.block<2, 2>(0, 0) = RzT * RaT;
      B(2, 2) = 1.0;
      const Eigen::Matrix3d Om = w * edge.information;
      const int ia = edge.from - 1, ib = edge.to - 1;  // -1: the fixed node
      const Eigen::Matrix3d Haa = A.transpose() * Om * A, Hab = A.transpose() * Om * B,
                            Hbb = B.transpose() * Om * B;
      auto add = [&](int bi, int bj, const Eigen::Matrix3d& M) {
        for (int r = 0; r < 3; ++r)
          for (int col = 0; col < 3; ++col) triplets.emplace_back(3 * bi + r, 3 * bj + col, M(r, col));
      };
      if (ia >= 0) {
        add(ia, ia, Haa);
        b.segment<3>(3 * ia) += A.transpose() * Om * e;
        diag.segment<3>(3 * ia) += Haa.diagonal();
      }
      if (ib >= 0) {
        add(ib, ib, Hbb);
        b.segment<3>(3 * ib) += B.transpose() * Om * e;
        diag.segment<3>(3 * ib) += Hbb.diagonal();
      }
      if (ia >= 0 && ib >= 0) {
        add(ia, ib, Hab);
        add(ib, ia, Hab.transpose());
      }
    }
    Eigen::SparseMatrix<double> H0(dim, dim);
    H0.setFromTriplets(triplets.begin(), triplets.end());

    // Levenberg-Marquardt: damp with lambda * diag(H) (plus a floor for nodes nothing constrains),
    // accept a step only if it lowers the robust cost.
    bool improved = false;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      Eigen::SparseMatrix<double> H = H0;
      for (int i = 0; i < dim; ++i) H.coeffRef(i, i) += lambda * diag(i) + 1e-9;
      if (!analysed) {
        solver.analyzePattern(H);
        analysed = true;
      }
      solver.factorize(H);
      if (solver.info() != Eigen::Success) {
        lambda *= 10.0;
        continue;
      }
      const Eigen::VectorXd dx = -solver.solve(b);
      if (!dx.allFinite()) {
        lambda *= 10.0;
        continue;
      }
      std::vector<Pose2D> trial = poses_;
      for (int i = 1; i < n; ++i) {
        trial[i].x += dx(3 * (i - 1));
        trial[i].y += dx(3 * (i - 1) + 1);
        trial[i].yaw = normalizeAngle(trial[i].yaw + dx(3 * (i - 1) + 2));
      }
      const double next = cost(trial, options.huber_delta);
      if (next <= current) {
        poses_.swap(trial);
        const double step = dx.cwiseAbs().maxCoeff();
        improved = true;
        lambda = std::max(1e-7, lambda * 0.2);
        const bool converged = step < options.converged_step || current - next <= 1e-9 * std::max(1.0, current);
        current = next;
        result.iterations = iter + 1;
        if (converged) {
          result.final_cost = current;
          return result;
        }
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;  // no damping gives a better cost: a (local) minimum
  }
  result.final_cost = current;
  return result;
}

PoseGraphResult PoseGraph::optimize(const PoseGraphOptions& options) {
  const std::vector<Pose2D> start = poses_;
  PoseGraphResult result = solve(options);
  const double initial = result.initial_cost;
  std::vector<int> disabled;
  for (int round = 0; round < options.max_outlier_rounds; ++round) {
    int worst = -1;
    double worst_chi2 = options.outlier_chi2;
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      if (!edges_[i].enabled || !edges_[i].robust) continue;
      const double c = chi2(edges_[i]);
      if (c > worst_chi2) {
        worst_chi2 = c;
        worst = static_cast<int>(i);
      }
    }
    if (worst < 0) break;
    // The worst disagreeing loop closure goes; the rest are re-solved from where they started,
    // so the outlier's pull leaves no trace.
    edges_[worst].enabled = false;
    disabled.push_back(worst);
    poses_ = start;
    result = solve(options);
  }
  result.initial_cost = initial;
  result.disabled = disabled;
  return result;
}

}  // namespace slam
}  // namespace stage_like_sim
