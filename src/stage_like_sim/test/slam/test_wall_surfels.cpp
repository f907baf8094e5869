#include <gtest/gtest.h>

#include <cmath>

#include "stage_like_sim/slam/likelihood_field.h"
#include "stage_like_sim/slam/wall_surfels.h"

using namespace stage_like_sim;  // shared geometry (Pose2D, Point2D, normalizeAngle)
using namespace stage_like_sim::slam;

// Returns spread along a wall at y = 0.43 give a linear surfel on the wall, normal towards the sensor.
TEST(WallSurfels, MeanAndNormalOfAWallCell) {
  WallSurfels s(0.1);
  for (int i = 0; i < 10; ++i) s.addHit(0.405 + 0.009 * i, 0.43, 0.45, -2.0);  // seen from below
  Surfel f;
  ASSERT_TRUE(s.surfel(CellIndex{4, 4}, &f));
  EXPECT_EQ(f.hits, 10);
  EXPECT_NEAR(f.mean_y, 0.43, 1e-9);
  EXPECT_NEAR(f.mean_x, 0.4455, 1e-9);
  EXPECT_TRUE(f.linear);
  EXPECT_NEAR(f.normal_x, 0.0, 1e-9);
  EXPECT_NEAR(f.normal_y, -1.0, 1e-9);  // points to the side the wall was seen from
  EXPECT_LT(f.view_y, -0.9);
}

TEST(WallSurfels, BlobIsNotLinearAndSparseCellsAreAbsent) {
  WallSurfels s(0.1);
  s.addHit(0.02, 0.02, 1.0, 1.0);
  s.addHit(0.08, 0.02, 1.0, 1.0);
  s.addHit(0.02, 0.08, 1.0, 1.0);
  s.addHit(0.08, 0.08, 1.0, 1.0);
  Surfel f;
  ASSERT_TRUE(s.surfel(CellIndex{0, 0}, &f));
  EXPECT_FALSE(f.linear);
  EXPECT_FALSE(s.surfel(CellIndex{1, 0}, &f));
  s.addHit(0.15, 0.05, 1.0, 1.0);
  EXPECT_FALSE(s.surfel(CellIndex{1, 0}, &f)) << "one return is not enough for a surfel";
  EXPECT_EQ(s.cells(), 2u);
}

// A wall along a cell boundary (y = 1.0) splits its returns between two rows of cells: each row's
// own surfel sits off the wall on its side, the fit over the neighbouring cells lies on the wall. The
// other face of the wall (seen from above) is left out of the fit.
TEST(WallSurfels, BlockSurfelOfAWallOnACellBoundaryLiesOnTheWall) {
  WallSurfels s(0.1);
  for (int i = 0; i < 60; ++i) {
    const double x = 0.305 + 0.0048 * i, y = 1.0 + ((i % 3) - 1) * 0.004;  // y = 0.996, 1.0, 1.004
    s.addHit(x, y, x - 1.0, 0.0);  // seen from below
  }
  s.addHit(0.42, 1.12, 0.4, 3.0);  // the far face of a 0.12 m thick wall, seen from above
  s.addHit(0.44, 1.12, 0.4, 3.0);
  Surfel low, high, block;
  ASSERT_TRUE(s.surfel(CellIndex{4, 9}, &low));
  ASSERT_TRUE(s.surfel(CellIndex{4, 10}, &high));
  EXPECT_NEAR(low.mean_y, 0.996, 1e-9);
  EXPECT_GT(high.mean_y, 1.0015);
  ASSERT_TRUE(s.blockSurfel(CellIndex{4, 10}, 0.4, 0.0, &block));
  EXPECT_TRUE(block.linear);
  EXPECT_NEAR(block.mean_y, 1.0, 1e-3);
  EXPECT_NEAR(block.normal_y, -1.0, 1e-3);
  EXPECT_EQ(block.hits, 60);  // every return of the lower face (x = 0.305 .. 0.59), not the far face's
  // From the other side only the far face is there: two hits, below the minimum.
  EXPECT_FALSE(s.blockSurfel(CellIndex{4, 11}, 0.4, 3.0, &block));
  EXPECT_FALSE(s.blockSurfel(CellIndex{40, 40}, 0.0, 0.0, &block));
}

TEST(LikelihoodField, PeaksOnWallsAndBoundsWithMaxPooling) {
  LogOddsGrid g(0.1);
  for (int x = 0; x < 20; ++x) g.update(CellIndex{x, 5}, 2.0f);
  LikelihoodField f;
  f.build(g, CellIndex{-5, -5}, CellIndex{25, 15}, 0.1, 0.0f);
  EXPECT_EQ(f.occupiedCells(), 20);
  EXPECT_FLOAT_EQ(f.at(10, 5), 1.0f);
  EXPECT_NEAR(f.at(10, 6), std::exp(-0.5), 1e-6);
  EXPECT_FLOAT_EQ(f.at(10, 9), 0.0f);  // beyond 3 sigma
  f.buildMaxPooled(4);
  for (int y = -5; y <= 15; ++y)
    for (int x = -5; x <= 21; ++x) {
      float m = 0.0f;
      for (int dy = 0; dy < 4; ++dy)
        for (int dx = 0; dx < 4; ++dx) m = std::max(m, f.at(x + dx, y + dy));
      ASSERT_FLOAT_EQ(f.pooledAt(x, y), m) << x << "," << y;
    }
}
