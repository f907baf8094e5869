#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "stage_like_sim/slam/beam_update.h"
#include "stage_like_sim/slam/correlative_scan_matcher.h"
#include "stage_like_sim/slam/observed_endpoints.h"
#include "synthetic_world.h"

using namespace stage_like_sim;
using namespace stage_like_sim::slam;
using stage_like_sim::slam::testing::LaserConfig;
using stage_like_sim::slam::testing::SyntheticWorld;

namespace {

constexpr float kOccupied = 0.0f;  // the matcher's default wall threshold

// A mapped corridor end: free space for x in [0, 3), y in [-1, 1); a wall along y = 1.05 (cells
// y in [1.0, 1.1)) for x in [0, 3), seen from the corridor's axis; an end wall along x = 3.05 for
// y in [-1, 0.5), seen from the origin. Beyond x = 3 for y >= 0.5 nothing is mapped (an opening).
struct Map {
  LogOddsGrid grid{0.1};
  WallSurfels surfels{0.1};
  Map() {
    for (int x = 0; x < 30; ++x)
      for (int y = -10; y < 10; ++y) grid.update({x, y}, -0.4f);
    for (int x = 0; x < 30; ++x) {
      grid.update({x, 10}, 2.0f);
      for (double dx : {0.02, 0.05, 0.08}) surfels.addHit(0.1 * x + dx, 1.05, 0.1 * x + dx, 0.0);
    }
    for (int y = -10; y < 5; ++y) {
      grid.update({30, y}, 2.0f);
      for (double dy : {0.02, 0.05, 0.08}) surfels.addHit(3.05, 0.1 * y + dy, 0.0, 0.0);
    }
  }
};

std::vector<ScanPoint> keep(const Map& m, const Pose2D& robot, const Point2D& laser,
                            const std::vector<ScanPoint>& pts) {
  return observedEndpoints(m.grid, m.surfels, robot, laser, pts, 0.4, kOccupied);
}

}  // namespace

TEST(ObservedEndpoints, KeepsWhatTheMapHasSeenAndDropsUnseenSpace) {
  const Map m;
  const std::vector<ScanPoint> kept = keep(m, Pose2D{}, {0.0, 0.0},
                                           {{2.0, 0.5, true},     // observed free cell: kept
                                            {3.05, 0.0, true},    // on the mapped end wall: kept
                                            {4.5, 0.8, true},     // through the opening, never observed: dropped
                                            {2.0, -0.5, false}}); // max-range reading: dropped
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_DOUBLE_EQ(kept[0].x, 2.0);
  EXPECT_DOUBLE_EQ(kept[1].x, 3.05);
}

// Too few explainable endpoints (entering unmapped space): every hit, so the match is still tried.
TEST(ObservedEndpoints, FallsBackToEveryHitBelowTheMinimum) {
  const Map m;
  const std::vector<ScanPoint> pts = {{2.0, 0.5, true}, {4.5, 0.8, true}, {5.0, 0.9, true}, {2.0, -0.5, false}};
  EXPECT_EQ(observedEndpoints(m.grid, m.surfels, Pose2D{}, {0.0, 0.0}, pts, 0.4, kOccupied, 1).size(), 1u);
  EXPECT_EQ(observedEndpoints(m.grid, m.surfels, Pose2D{}, {0.0, 0.0}, pts, 0.4, kOccupied, 2).size(), 3u);
}

// A prediction too far forward puts returns of the end wall behind it: they are the evidence that
// corrects the pose, so they stay, although they land in cells never observed.
TEST(ObservedEndpoints, KeepsEndpointsBehindAMappedWall) {
  const Map m;
  const std::vector<ScanPoint> kept = keep(m, Pose2D{}, {0.0, 0.0}, {{3.3, 0.0, true}, {1.0, 1.25, true}});
  ASSERT_EQ(kept.size(), 2u);
}

// A grazing return further along the side wall, past its mapped part: its beam runs through the
// mapped wall's cells just before its end, but it lies on that wall's surface, not behind it: it
// is a part of the wall not mapped yet, the kind of endpoint that would pull the match back.
TEST(ObservedEndpoints, DropsGrazingReturnsOnTheUnmappedContinuationOfAWall) {
  const Map m;
  const std::vector<ScanPoint> kept = keep(m, Pose2D{0.0, 0.8, 0.0}, {0.0, 0.0}, {{3.2, 0.25, true}});
  EXPECT_TRUE(kept.empty());
}

TEST(ObservedEndpoints, PlacesTheBeamAtTheRobotPoseAndLaserMounting) {
  const Map m;
  // Robot at (4, 0) facing -x, laser 0.5 m ahead of it (x = 3.5 in the map): an endpoint 2.5 m
  // ahead of the robot is at x = 1.5 (observed), one 0.2 m ahead at x = 3.8 (never observed).
  const std::vector<ScanPoint> kept = keep(m, Pose2D{4.0, 0.0, M_PI}, {0.5, 0.0}, {{2.5, 0.0, true}, {0.2, 0.0, true}});
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_DOUBLE_EQ(kept[0].x, 2.5);
}

namespace {
// Along-corridor error of the match of the scan from x = 2.2 m (exact prediction) against a
// corridor mapped from exact poses up to x = 2 m, over ten noise draws and lateral positions:
// mean and worst.
std::pair<double, double> alongCorridorError(bool observed_only) {
  SyntheticWorld world;
  world.addSegment(-2.0, -1.0, 40.0, -1.0);
  world.addSegment(-2.0, 1.0, 40.0, 1.0);
  world.addSegment(-2.0, -1.0, -2.0, 1.0);
  double worst = 0.0, sum = 0.0;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    std::mt19937 rng(seed);
    LaserConfig laser;
    LogOddsGrid grid(0.1);
    WallSurfels surfels(0.1);
    BeamUpdater updater;
    const double lateral = -0.3 + 0.06 * seed;
    for (double x = 0.0; x <= 2.0 + 1e-9; x += 0.2)
      updater.integrate(grid, Pose2D{x, lateral, 0.0}, scanToPoints(world.scan(Pose2D{x, lateral, 0.0}, laser, &rng)),
                        &surfels);
    const Pose2D truth{2.2, lateral, 0.0};
    std::vector<ScanPoint> pts = scanToPoints(world.scan(truth, laser, &rng));
    if (observed_only) pts = observedEndpoints(grid, surfels, truth, {0.0, 0.0}, pts, 0.4, kOccupied);
    CorrelativeScanMatcher matcher;
    const ScanMatch m = matcher.match(grid, &surfels, pts, truth);
    EXPECT_TRUE(m.accepted);
    const double along = m.pose.x - truth.x;
    worst = std::max(worst, std::fabs(along));
    sum += along;
  }
  return {sum / 10.0, worst};
}
}  // namespace

// The mechanism behind the shortened corridors: with every endpoint, the few returns from the
// walls ahead that the map has not seen yet pull some matches back by a whole cell; with only the
// endpoints the map can explain, no match moves off the (exact) prediction by more than a centimetre.
TEST(ObservedEndpoints, NewWallsNoLongerPullTheMatchBack) {
  const auto all = alongCorridorError(false), observed = alongCorridorError(true);
  RecordProperty("mean_along_error_all_m", std::to_string(all.first));
  RecordProperty("mean_along_error_observed_m", std::to_string(observed.first));
  EXPECT_GT(all.second, 0.05) << "the test needs the pull it is about";
  EXPECT_LT(all.first, -0.01);
  EXPECT_LT(observed.second, 0.01);
}
