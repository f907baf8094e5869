#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "stage_like_sim/slam/beam_update.h"
#include "stage_like_sim/slam/correlative_scan_matcher.h"
#include "synthetic_world.h"

using namespace stage_like_sim;  // shared geometry (Pose2D, Point2D, normalizeAngle)
using namespace stage_like_sim::slam;
using stage_like_sim::slam::testing::LaserConfig;
using stage_like_sim::slam::testing::makeOfficeWorld;
using stage_like_sim::slam::testing::SyntheticWorld;

namespace {
// A map of the office built from noisy scans at known poses along the corridor and in two rooms.
struct Map {
  LogOddsGrid grid{0.1};
  WallSurfels surfels{0.1};
};
Map mapOfOffice(const SyntheticWorld& world, std::mt19937* rng) {
  Map map;
  BeamUpdater updater;
  LaserConfig laser;
  for (const Pose2D& p : {Pose2D{0, 0, 0}, Pose2D{2, 0, 0.3}, Pose2D{4, 0, -0.2}, Pose2D{6, 0, 0.1},
                          Pose2D{8, 0, 0.0}, Pose2D{10, 0, 0.5}, Pose2D{2.5, 2.5, 1.6}, Pose2D{2.5, -2.5, -1.5}})
    updater.integrate(map.grid, p, scanToPoints(world.scan(p, laser, rng)), &map.surfels);
  return map;
}

struct Offset {
  double dx, dy, dtheta;
};
}  // namespace

class ScanMatcherRecoversOffset : public ::testing::TestWithParam<Offset> {};

// The matcher recovers a known error of the prediction (the drift odometry would have).
TEST_P(ScanMatcherRecoversOffset, FromAPerturbedPrediction) {
  const SyntheticWorld world = makeOfficeWorld();
  std::mt19937 rng(7);
  const Map map = mapOfOffice(world, &rng);
  CorrelativeScanMatcher matcher;
  LaserConfig laser;
  for (const Pose2D& truth : {Pose2D{3.1, 0.2, 0.15}, Pose2D{7.2, -0.3, -0.4}, Pose2D{2.2, 2.0, 1.0}}) {
    const Offset o = GetParam();
    const Pose2D prediction{truth.x + o.dx, truth.y + o.dy, truth.yaw + o.dtheta};
    const ScanMatch m = matcher.match(map.grid, &map.surfels, scanToPoints(world.scan(truth, laser, &rng)), prediction);
    ASSERT_TRUE(m.accepted) << "score " << m.score;
    EXPECT_NEAR(m.pose.x, truth.x, 0.04);  // under half a cell, also along the corridor
    EXPECT_NEAR(m.pose.y, truth.y, 0.04);
    EXPECT_NEAR(normalizeAngle(m.pose.yaw - truth.yaw), 0.0, 0.01);
    EXPECT_GT(m.score, 0.5);
    // The branch-and-bound search evaluates far fewer poses than the full fine grid.
    EXPECT_LT(m.evaluated, m.candidates / 2);
  }
}

INSTANTIATE_TEST_SUITE_P(KnownOffsets, ScanMatcherRecoversOffset,
                         ::testing::Values(Offset{0.2, -0.15, 0.08}, Offset{-0.25, 0.1, -0.15},
                                           Offset{0.0, 0.22, 0.0}, Offset{0.05, 0.05, 0.18}));

// Branch and bound is exact: the same discrete optimum as evaluating every pose of the window.
TEST(ScanMatcher, BranchAndBoundEqualsExhaustiveSearch) {
  const SyntheticWorld world = makeOfficeWorld();
  std::mt19937 rng(11);
  const Map map = mapOfOffice(world, &rng);
  ScanMatcherParams exhaustive;
  exhaustive.refine = false;
  exhaustive.coarse_block = 1;
  ScanMatcherParams bnb = exhaustive;
  bnb.coarse_block = 4;
  CorrelativeScanMatcher a(exhaustive), b(bnb);
  const Pose2D truth{5.0, 0.3, 0.2};
  const auto points = scanToPoints(world.scan(truth, LaserConfig(), &rng));
  const Pose2D prediction{5.17, 0.18, 0.27};
  const ScanMatch ma = a.match(map.grid, nullptr, points, prediction), mb = b.match(map.grid, nullptr, points, prediction);
  EXPECT_DOUBLE_EQ(ma.pose.x, mb.pose.x);
  EXPECT_DOUBLE_EQ(ma.pose.y, mb.pose.y);
  EXPECT_DOUBLE_EQ(ma.pose.yaw, mb.pose.yaw);
  EXPECT_LT(mb.evaluated, ma.evaluated);
}

TEST(ScanMatcher, RejectsMatchOnEmptyMapAndKeepsPrediction) {
  const SyntheticWorld world = makeOfficeWorld();
  LogOddsGrid empty(0.1);
  CorrelativeScanMatcher matcher;
  const Pose2D prediction{1.0, 0.1, 0.2};
  const ScanMatch m = matcher.match(empty, nullptr, scanToPoints(world.scan(prediction, LaserConfig(), nullptr)), prediction);
  EXPECT_FALSE(m.accepted);
  EXPECT_DOUBLE_EQ(m.pose.x, prediction.x);
  EXPECT_DOUBLE_EQ(m.pose.yaw, prediction.yaw);
}

TEST(ScanMatcher, RejectsScanThatDoesNotFitTheMap) {
  // Map of one room, scan taken in a completely different room shape.
  SyntheticWorld mapped, other;
  mapped.addBox(-2, -2, 2, 2);
  other.addBox(-0.6, -5, 0.6, 5);
  LogOddsGrid grid(0.1);
  BeamUpdater updater;
  LaserConfig laser;
  updater.integrate(grid, Pose2D{}, scanToPoints(mapped.scan(Pose2D{}, laser, nullptr)));
  CorrelativeScanMatcher matcher;
  const ScanMatch m = matcher.match(grid, nullptr, scanToPoints(other.scan(Pose2D{}, laser, nullptr)), Pose2D{});
  EXPECT_FALSE(m.accepted) << "score " << m.score;
}

TEST(ScanMatcher, TooFewPointsAreRejected) {
  LogOddsGrid grid(0.1);
  grid.update(CellIndex{10, 0}, 2.0f);
  CorrelativeScanMatcher matcher;
  const ScanMatch m = matcher.match(grid, nullptr, {{1.05, 0.05, true}}, Pose2D{});
  EXPECT_FALSE(m.accepted);
  EXPECT_EQ(m.points, 1);
}

// The endpoint filter must not depend on the sweep order of the laser (an order-dependent
// filter biased the heading estimate in the simulator runs).
TEST(ScanMatcher, EndpointFilterIsOrderIndependent) {
  std::vector<ScanPoint> pts;
  for (int i = 0; i < 200; ++i) pts.push_back({2.0 + 0.004 * i, 1.0 + 0.001 * i, i % 7 != 0});
  std::vector<ScanPoint> reversed(pts.rbegin(), pts.rend());
  auto a = decimateHits(pts, 0.05), b = decimateHits(reversed, 0.05);
  ASSERT_EQ(a.size(), b.size());
  auto by_x = [](const ScanPoint& l, const ScanPoint& r) { return l.x < r.x; };
  std::sort(a.begin(), a.end(), by_x);
  std::sort(b.begin(), b.end(), by_x);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].x, b[i].x, 1e-9);
    EXPECT_NEAR(a[i].y, b[i].y, 1e-9);
  }
  EXPECT_LT(a.size(), 30u);
  EXPECT_EQ(decimateHits(pts, 0.0).size(), 171u);  // spacing 0: every hit
}
