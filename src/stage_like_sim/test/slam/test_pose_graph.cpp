#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "stage_like_sim/slam/pose_graph.h"
#include "drifting_chain.h"

using namespace stage_like_sim;
using namespace stage_like_sim::slam;

namespace {

using stage_like_sim::slam::testing::rectangleLaps;
using Problem = stage_like_sim::slam::testing::DriftingChain;

Problem makeProblem(int laps, unsigned seed) { return stage_like_sim::slam::testing::driftingChain(laps, seed); }

PoseGraphEdge loopEdge(const std::vector<Pose2D>& truth, int from, int to, const Pose2D& error = Pose2D{}) {
  PoseGraphEdge e;
  e.from = from;
  e.to = to;
  e.measurement = compose(between(truth[from], truth[to]), error);
  e.information = Eigen::Vector3d(1.0 / (0.05 * 0.05), 1.0 / (0.05 * 0.05), 1.0 / (0.01 * 0.01)).asDiagonal();
  e.robust = true;
  return e;
}

double maxError(const std::vector<Pose2D>& est, const std::vector<Pose2D>& truth) {
  double m = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) m = std::max(m, std::hypot(est[i].x - truth[i].x, est[i].y - truth[i].y));
  return m;
}

}  // namespace

TEST(PoseGraph, EdgeErrorIsZeroForAConsistentMeasurement) {
  const Pose2D a{1.0, 2.0, 0.5}, b{-3.0, 0.5, -2.9};
  EXPECT_NEAR(edgeError(a, b, between(a, b)).norm(), 0.0, 1e-12);
  const Eigen::Vector3d e = edgeError(a, b, compose(between(a, b), Pose2D{0.1, 0.0, 0.0}));
  EXPECT_NEAR(e.norm(), 0.1, 1e-9);
}

// Consistent measurements from a perturbed start: the optimum is the ground truth (up to the fixed node 0).
TEST(PoseGraph, ConvergesToTheExactSolutionFromAPerturbedStart) {
  const std::vector<Pose2D> truth = rectangleLaps(1);
  PoseGraph g;
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    Pose2D p = truth[i];
    if (i > 0) {
      p.x += 0.3 * noise(rng);
      p.y += 0.3 * noise(rng);
      p.yaw += 0.05 * noise(rng);
    }
    g.addNode(p);
  }
  for (std::size_t i = 1; i < truth.size(); ++i) {
    PoseGraphEdge e;
    e.from = static_cast<int>(i) - 1;
    e.to = static_cast<int>(i);
    e.measurement = between(truth[i - 1], truth[i]);
    g.addEdge(e);
  }
  g.addEdge(loopEdge(truth, 0, static_cast<int>(truth.size()) - 1));
  const PoseGraphResult r = g.optimize();
  EXPECT_LT(r.final_cost, 1e-8);
  EXPECT_LT(maxError(g.poses(), truth), 1e-4);
  EXPECT_TRUE(r.disabled.empty());
}

// Drifting odometry over two laps plus one loop closure per lap: the optimised trajectory is
// within a few centimetres of the truth while dead reckoning is metres off.
TEST(PoseGraph, RecoversTheTrajectoryFromNoisyOdometryAndLoopEdges) {
  Problem p = makeProblem(2, 7);
  const int n = static_cast<int>(p.truth.size());
  const int lap = n / 2;
  const double before = maxError(p.graph.poses(), p.truth);
  EXPECT_GT(before, 1.0) << "the test needs odometry that drifts";
  // The second lap re-recognises the first every 5 m, and the end is back at the start.
  for (int k = 0; k < lap; k += 10) p.graph.addEdge(loopEdge(p.truth, k, lap + k));
  p.graph.addEdge(loopEdge(p.truth, lap, n - 1));
  const PoseGraphResult r = p.graph.optimize();
  const double after = maxError(p.graph.poses(), p.truth);
  EXPECT_LT(after, 0.2);
  EXPECT_LT(after, 0.2 * before);
  EXPECT_LT(std::hypot(p.graph.poses().back().x - p.truth.back().x, p.graph.poses().back().y - p.truth.back().y), 0.1);
  EXPECT_LT(r.final_cost, r.initial_cost);
  EXPECT_TRUE(r.disabled.empty()) << "a true loop must not be switched off";
  RecordProperty("max_error_before_m", std::to_string(before));
  RecordProperty("max_error_after_m", std::to_string(after));
}

// A false loop (two places 5 m apart declared the same) among true ones: with the robust
// kernel and the outlier gate it is switched off and the graph stays close to the truth;
// the same edges without robustness wreck it (so the test can tell the difference).
TEST(PoseGraph, FalseLoopIsSwitchedOffAndDoesNotWreckTheGraph) {
  for (const bool robust : {true, false}) {
    Problem p = makeProblem(2, 11);
    const int n = static_cast<int>(p.truth.size());
    const int lap = n / 2;
    for (int k = 0; k < lap; k += 10) p.graph.addEdge(loopEdge(p.truth, k, lap + k));
    p.graph.addEdge(loopEdge(p.truth, lap, n - 1));
    // Node 5 (x = 2.5 m) and node lap + 15 (x = 7.5 m, same side) "matched" as the same place.
    PoseGraphEdge wrong = loopEdge(p.truth, 5, lap + 15);
    wrong.measurement = Pose2D{0.0, 0.0, 0.0};
    const int wrong_index = p.graph.addEdge(wrong);
    for (PoseGraphEdge& e : p.graph.edges()) e.robust = e.robust && robust;
    PoseGraphOptions options;
    const PoseGraphResult r = p.graph.optimize(options);
    const double after = maxError(p.graph.poses(), p.truth);
    if (robust) {
      ASSERT_EQ(r.disabled.size(), 1u);
      EXPECT_EQ(r.disabled[0], wrong_index);
      EXPECT_FALSE(p.graph.edges()[wrong_index].enabled);
      EXPECT_LT(after, 0.2);
    } else {
      EXPECT_TRUE(r.disabled.empty());
      EXPECT_GT(after, 1.0);
    }
  }
}

// Huber alone (no outlier gate) bounds the pull of a false loop.
TEST(PoseGraph, HuberKernelBoundsTheInfluenceOfAFalseLoop) {
  double errors[2];
  for (int robust = 0; robust < 2; ++robust) {
    Problem p = makeProblem(2, 11);
    const int n = static_cast<int>(p.truth.size());
    p.graph.addEdge(loopEdge(p.truth, 0, n / 2));
    PoseGraphEdge wrong = loopEdge(p.truth, 5, n / 2 + 15);
    wrong.measurement = Pose2D{0.0, 0.0, 0.0};
    wrong.robust = robust != 0;
    p.graph.addEdge(wrong);
    PoseGraphOptions options;
    options.max_outlier_rounds = 0;
    p.graph.optimize(options);
    errors[robust] = maxError(p.graph.poses(), p.truth);
  }
  EXPECT_LT(errors[1], 0.5 * errors[0]) << "least squares " << errors[0] << " m, Huber " << errors[1] << " m";
}
