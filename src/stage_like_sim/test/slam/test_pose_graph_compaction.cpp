#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/LU>

#include "stage_like_sim/slam/pose_graph.h"
#include "stage_like_sim/slam/pose_graph_compaction.h"
#include "drifting_chain.h"

using namespace stage_like_sim;
using namespace stage_like_sim::slam;

namespace {

PoseGraphEdge edge(int from, int to, const Pose2D& z, const Eigen::Vector3d& sigma, bool robust = false) {
  PoseGraphEdge e;
  e.from = from;
  e.to = to;
  e.measurement = z;
  e.information = sigma.cwiseProduct(sigma).cwiseInverse().asDiagonal();
  e.robust = robust;
  return e;
}

// The drifting chain of drifting_chain.h, twice around, with loop edges from the second lap to the
// first every 10 nodes (as test_pose_graph.cpp's recovery test).
struct Laps {
  std::vector<Pose2D> truth;
  PoseGraph graph;
  std::vector<char> has_loop;
};
Laps twoLaps(double turn_error) {
  slam::testing::DriftingChain chain = slam::testing::driftingChain(2, 7, turn_error);
  Laps p{chain.truth, chain.graph, {}};
  const int n = static_cast<int>(p.truth.size()), lap = n / 2;
  p.has_loop.assign(n, 0);
  for (int k = 0; k < lap; k += 10) {
    p.graph.addEdge(edge(k, lap + k, between(p.truth[k], p.truth[lap + k]), Eigen::Vector3d(0.05, 0.05, 0.01), true));
    p.has_loop[k] = p.has_loop[lap + k] = 1;
  }
  return p;
}

}  // namespace

// a with only a heading uncertainty, then 1 m straight on: the heading error swings the end point
// sideways (here along -x, the heading being +90 degrees), b's own noise adds rotated into the frame.
TEST(PoseGraphCompaction, ComposedEdgePropagatesTheCovariance) {
  const double st = 0.02, sb = 0.03, tiny = 1e-4;
  const PoseGraphEdge a = edge(3, 4, Pose2D{1.0, 0.0, M_PI / 2}, Eigen::Vector3d(tiny, tiny, st));
  const PoseGraphEdge b = edge(4, 5, Pose2D{1.0, 0.0, 0.0}, Eigen::Vector3d(sb, 2 * sb, tiny));
  const PoseGraphEdge z = composeChainEdges(a, b);
  EXPECT_EQ(z.from, 3);
  EXPECT_EQ(z.to, 5);
  EXPECT_NEAR(z.measurement.x, 1.0, 1e-12);
  EXPECT_NEAR(z.measurement.y, 1.0, 1e-12);
  EXPECT_NEAR(z.measurement.yaw, M_PI / 2, 1e-12);
  const Eigen::Matrix3d cov = z.information.inverse();
  // x: tiny^2 + st^2 (the swing) + (2 sb)^2 (b's y, rotated onto -x); y: tiny^2 + sb^2.
  EXPECT_NEAR(cov(0, 0), tiny * tiny + st * st + 4 * sb * sb, 1e-9);
  EXPECT_NEAR(cov(1, 1), tiny * tiny + sb * sb, 1e-9);
  EXPECT_NEAR(cov(2, 2), st * st + tiny * tiny, 1e-9);
  EXPECT_NEAR(cov(0, 2), -st * st, 1e-9);  // the swing and the heading move together
}

// Removing the nodes between loop edges: the kept nodes optimise close to where the full graph puts
// them (the composition is exact, its covariance first order at the measurements, so the optimum
// moves by a few cm with white noise and by up to 0.1 m with the heading drift of a bad odometry,
// 0.03 rad per corner), and the compacted graph stays about as close to the truth as the full one.
TEST(PoseGraphCompaction, KeptNodesOptimiseAsInTheFullGraph) {
  for (const double turn_error : {0.0, 0.03}) {
    Laps full = twoLaps(turn_error);
    Laps thin = twoLaps(turn_error);
    const int n = full.graph.nodeCount();
    full.graph.optimize();
    const ChainCompaction c = compactChain(&thin.graph, std::vector<char>(n, 1));
    EXPECT_GT(c.removed_nodes, n / 2);
    EXPECT_EQ(thin.graph.nodeCount(), n - c.removed_nodes);
    EXPECT_EQ(c.dropped_confirming_edges, 0);
    for (int i = 0; i < n; ++i)
      if (full.has_loop[i] || i == 0 || i == n - 1) EXPECT_GE(c.old_to_new[i], 0) << "node " << i;
    thin.graph.optimize();
    double worst = 0.0, full_error = 0.0, thin_error = 0.0;
    for (int i = 0; i < n; ++i) {
      if (c.old_to_new[i] < 0) continue;
      const Pose2D& t = full.truth[i];
      const Pose2D& a = full.graph.poses()[i];
      const Pose2D& b = thin.graph.poses()[c.old_to_new[i]];
      worst = std::max(worst, std::hypot(a.x - b.x, a.y - b.y));
      full_error = std::max(full_error, std::hypot(a.x - t.x, a.y - t.y));
      thin_error = std::max(thin_error, std::hypot(b.x - t.x, b.y - t.y));
    }
    EXPECT_LT(worst, turn_error == 0.0 ? 0.05 : 0.15);
    EXPECT_LT(thin_error, 0.2);
    EXPECT_LT(thin_error, 1.3 * full_error);
    RecordProperty(turn_error == 0.0 ? "white_noise_full_error_m" : "drift_full_error_m", std::to_string(full_error));
    RecordProperty(turn_error == 0.0 ? "white_noise_max_difference_m" : "drift_max_difference_m", std::to_string(worst));
    RecordProperty(turn_error == 0.0 ? "white_noise_max_error_m" : "drift_max_error_m", std::to_string(thin_error));
  }
}

// Confirming loop edges go with their node; any other loop edge, a broken chain and the two ends keep it.
TEST(PoseGraphCompaction, OnlyChainAndConfirmingEdgesLetANodeGo) {
  PoseGraph g;
  for (int i = 0; i < 8; ++i) g.addNode(Pose2D{0.5 * i, 0.0, 0.0});
  const Eigen::Vector3d s(0.01, 0.01, 0.002);
  for (int i = 0; i + 1 < 8; ++i)
    if (i != 5) g.addEdge(edge(i, i + 1, Pose2D{0.5, 0.0, 0.0}, s));  // no chain edge 5 -> 6
  PoseGraphEdge confirming = edge(0, 2, Pose2D{1.0, 0.0, 0.0}, s, true);
  confirming.confirming = true;
  g.addEdge(confirming);
  g.addEdge(edge(0, 3, Pose2D{1.5, 0.0, 0.0}, s, true));  // a closure that moved the map
  const ChainCompaction c = compactChain(&g, std::vector<char>(8, 1));
  const std::vector<int> expected = {0, -1, -1, 1, -1, 2, 3, 4};  // 1, 2 and 4 go; 3 has a loop, 5-6 broken
  EXPECT_EQ(c.old_to_new, expected);
  EXPECT_EQ(c.removed_nodes, 3);
  EXPECT_EQ(c.dropped_confirming_edges, 1);
  ASSERT_EQ(g.nodeCount(), 5);
  // Edges: 0->3 merged (as 0->1), 3->5 merged (as 1->2), 6->7 (as 3->4), the loop 0->3 (as 0->1).
  ASSERT_EQ(g.edges().size(), 4u);
  EXPECT_EQ(g.edges()[0].from, 0);
  EXPECT_EQ(g.edges()[0].to, 1);
  EXPECT_NEAR(g.edges()[0].measurement.x, 1.5, 1e-12);
  EXPECT_EQ(g.edges()[1].to, 2);
  EXPECT_NEAR(g.edges()[1].measurement.x, 1.0, 1e-12);
  EXPECT_TRUE(g.edges()[3].robust);
  EXPECT_EQ(g.edges()[3].to, 1);
  // Nothing marked: nothing changes.
  const ChainCompaction none = compactChain(&g, std::vector<char>(5, 0));
  EXPECT_EQ(none.removed_nodes, 0);
  EXPECT_EQ(g.nodeCount(), 5);
}
