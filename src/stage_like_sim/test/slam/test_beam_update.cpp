#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "stage_like_sim/slam/beam_update.h"
#include "synthetic_world.h"

using namespace stage_like_sim;  // shared geometry (Pose2D, Point2D, normalizeAngle)
using namespace stage_like_sim::slam;
using stage_like_sim::slam::testing::LaserConfig;
using stage_like_sim::slam::testing::SyntheticWorld;

namespace {
LaserScan2D singleBeam(float range, float range_max = 10.0f) {
  LaserScan2D s;
  s.angle_min = 0.0;
  s.angle_increment = 0.01;
  s.range_min = 0.05;
  s.range_max = range_max;
  s.ranges = {range};
  return s;
}
}  // namespace

TEST(LaserScan, ClassifiesReadings) {
  LaserScan2D s = singleBeam(1.0f);
  s.ranges = {1.0f, std::numeric_limits<float>::quiet_NaN(), 0.01f, 10.0f,
              std::numeric_limits<float>::infinity(), -1.0f};
  const auto pts = scanToPoints(s);
  ASSERT_EQ(pts.size(), 3u);  // NaN, below range_min and negative are dropped
  EXPECT_TRUE(pts[0].hit);
  EXPECT_FALSE(pts[1].hit);   // == range_max
  EXPECT_FALSE(pts[2].hit);   // +inf
  EXPECT_NEAR(std::hypot(pts[2].x, pts[2].y), 10.0, 1e-9);
  // A usable range shorter than the sensor's turns far returns into clearing-only beams.
  s.ranges = {6.0f};
  const auto far = scanToPoints(s, 5.0);
  ASSERT_EQ(far.size(), 1u);
  EXPECT_FALSE(far[0].hit);
  EXPECT_NEAR(std::hypot(far[0].x, far[0].y), 5.0, 1e-9);
}

TEST(BeamUpdate, FreeAlongTheRayOccupiedAtTheHit) {
  LogOddsGrid g(0.1);
  BeamUpdater updater;
  // Laser at (0.05, 0.05) looking along +x, return at 1.0 m: the hit is in cell 10.
  updater.integrate(g, Pose2D{0.05, 0.05, 0.0}, scanToPoints(singleBeam(1.0f)));
  for (int x = 0; x < 10; ++x) {
    EXPECT_TRUE(g.known(CellIndex{x, 0}));
    EXPECT_LT(g.logOdds(CellIndex{x, 0}), 0.0f) << "cell " << x;
  }
  EXPECT_GT(g.logOdds(CellIndex{10, 0}), 0.0f);
  EXPECT_FALSE(g.known(CellIndex{11, 0}));
  EXPECT_FALSE(g.known(CellIndex{5, 1}));
}

TEST(BeamUpdate, MaxRangeReadingClearsButMarksNothing) {
  LogOddsGrid g(0.1);
  BeamUpdater updater;
  updater.integrate(g, Pose2D{0.05, 0.05, 0.0}, scanToPoints(singleBeam(3.0f, 3.0f)));
  int known = 0;
  for (int x = -5; x < 40; ++x) {
    if (!g.known(CellIndex{x, 0})) continue;
    ++known;
    EXPECT_LT(g.logOdds(CellIndex{x, 0}), 0.0f) << "cell " << x;
  }
  EXPECT_EQ(known, 31);  // cells 0..30: the endpoint at x = 3.05 lies in cell 30
  EXPECT_FALSE(g.known(CellIndex{31, 0}));
}

TEST(BeamUpdate, ACellIsUpdatedOncePerScanAndHitsWin) {
  LogOddsGrid g(0.1);
  BeamModel model;
  BeamUpdater updater(model);
  // Two beams of one scan end in the same cell: one as a hit, one passing through it.
  std::vector<ScanPoint> pts = {{1.0, 0.0, true}, {1.0, 0.0, true}, {1.5, 0.0, true}};
  updater.integrate(g, Pose2D{0.05, 0.05, 0.0}, pts);
  EXPECT_FLOAT_EQ(g.logOdds(CellIndex{10, 0}), model.log_odds_hit);
  EXPECT_FLOAT_EQ(g.logOdds(CellIndex{3, 0}), model.log_odds_miss);
}

// A full scan in a room: every occupied cell lies on a wall (within a cell's diagonal),
// and the room's interior in view becomes free.
TEST(BeamUpdate, RoomScanMarksWallsAndClearsInterior) {
  SyntheticWorld world;
  world.addBox(-2.0, -1.5, 3.0, 2.5);
  LaserConfig laser;
  laser.sigma = 0.0;
  laser.fov = 2 * M_PI - 0.01;
  laser.beams = 720;
  LogOddsGrid g(0.1);
  BeamUpdater updater;
  const Pose2D pose{0.03, 0.02, 0.3};
  updater.integrate(g, pose, scanToPoints(world.scan(pose, laser, nullptr)));
  int occupied = 0;
  for (int y = g.knownMin().y; y <= g.knownMax().y; ++y) {
    for (int x = g.knownMin().x; x <= g.knownMax().x; ++x) {
      const CellIndex c{x, y};
      if (!g.known(c) || g.logOdds(c) <= 0.0f) continue;
      ++occupied;
      double cx, cy;
      g.cellCenter(c, &cx, &cy);
      EXPECT_LE(world.distanceToWall(cx, cy), 0.0708) << "cell " << x << "," << y;
    }
  }
  EXPECT_GT(occupied, 120);  // the 18 m outline at 0.1 m
  for (double x = -1.7; x <= 2.7; x += 0.2)
    for (double y = -1.2; y <= 2.2; y += 0.2) EXPECT_LT(g.logOdds(g.cellOf(x, y)), 0.0f) << x << "," << y;
}
