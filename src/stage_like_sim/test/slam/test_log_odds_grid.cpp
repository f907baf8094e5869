#include <gtest/gtest.h>

#include "stage_like_sim/slam/log_odds_grid.h"
#include "stage_like_sim/slam/occupancy_export.h"

using namespace stage_like_sim;  // shared geometry (Pose2D, Point2D, normalizeAngle)
using namespace stage_like_sim::slam;

TEST(LogOddsGrid, UnknownUntilUpdated) {
  LogOddsGrid g(0.1);
  EXPECT_FALSE(g.hasKnownCells());
  EXPECT_FALSE(g.known(CellIndex{3, 4}));
  EXPECT_FLOAT_EQ(g.logOdds(CellIndex{3, 4}), 0.0f);
  g.update(CellIndex{3, 4}, 0.85f);
  EXPECT_TRUE(g.known(CellIndex{3, 4}));
  EXPECT_NEAR(g.probability(CellIndex{3, 4}), 0.7, 1e-3);
}

TEST(LogOddsGrid, CellOfUsesFloorForNegativeCoordinates) {
  LogOddsGrid g(0.1);
  const CellIndex c = g.cellOf(-0.01, 0.15);
  EXPECT_EQ(c.x, -1);
  EXPECT_EQ(c.y, 1);
}

TEST(LogOddsGrid, ClampsLogOdds) {
  LogOddsGrid g(0.1, -2.0f, 3.5f);
  for (int i = 0; i < 100; ++i) g.update(CellIndex{0, 0}, 0.85f);
  EXPECT_FLOAT_EQ(g.logOdds(CellIndex{0, 0}), 3.5f);
  for (int i = 0; i < 100; ++i) g.update(CellIndex{0, 0}, -0.4f);
  EXPECT_FLOAT_EQ(g.logOdds(CellIndex{0, 0}), -2.0f);
}

// Growth: the storage extends in every direction, without a size cap, and keeps old values.
TEST(LogOddsGrid, GrowsInEveryDirectionKeepingValues) {
  LogOddsGrid g(0.1);
  g.update(CellIndex{0, 0}, 1.0f);
  g.update(CellIndex{5, -7}, -1.0f);
  const int w0 = g.storageWidth(), h0 = g.storageHeight();
  // 300 m east and 150 m south-west: far outside the first allocation.
  g.update(CellIndex{3000, 3}, 2.0f);
  g.update(CellIndex{-1500, -1500}, -0.5f);
  EXPECT_GT(g.storageWidth(), w0);
  EXPECT_GT(g.storageHeight(), h0);
  EXPECT_FLOAT_EQ(g.logOdds(CellIndex{0, 0}), 1.0f);
  EXPECT_FLOAT_EQ(g.logOdds(CellIndex{5, -7}), -1.0f);
  EXPECT_FLOAT_EQ(g.logOdds(CellIndex{3000, 3}), 2.0f);
  EXPECT_FLOAT_EQ(g.logOdds(CellIndex{-1500, -1500}), -0.5f);
  EXPECT_FALSE(g.known(CellIndex{100, 100}));
  EXPECT_EQ(g.knownMin().x, -1500);
  EXPECT_EQ(g.knownMin().y, -1500);
  EXPECT_EQ(g.knownMax().x, 3000);
  EXPECT_EQ(g.knownMax().y, 3);
}

TEST(LogOddsGrid, VersionChangesOnUpdate) {
  LogOddsGrid g(0.1);
  const auto v0 = g.version();
  g.update(CellIndex{1, 1}, 0.1f);
  EXPECT_NE(g.version(), v0);
}

TEST(LogOddsGrid, RejectsBadResolution) {
  EXPECT_THROW(LogOddsGrid(0.0), std::invalid_argument);
  EXPECT_THROW(LogOddsGrid(-0.1), std::invalid_argument);
}

TEST(OccupancyExport, CropsToObservedCellsWithTrinaryValues) {
  LogOddsGrid g(0.1);
  g.update(CellIndex{-2, 1}, 0.85f);  // occupied (p = 0.70)
  g.update(CellIndex{1, 3}, -0.4f);   // free
  const OccupancyGridData d = exportOccupancy(g);
  EXPECT_EQ(d.width, 4);
  EXPECT_EQ(d.height, 3);
  EXPECT_NEAR(d.origin_x, -0.2, 1e-12);
  EXPECT_NEAR(d.origin_y, 0.1, 1e-12);
  ASSERT_EQ(d.data.size(), 12u);
  EXPECT_EQ(d.data[0], 100);               // (-2, 1)
  EXPECT_EQ(d.data[2 * 4 + 3], 0);         // (1, 3)
  EXPECT_EQ(d.data[1 * 4 + 1], -1);        // never observed
  ExportParams probs;
  probs.probabilities = true;
  EXPECT_EQ(exportOccupancy(g, probs).data[0], 70);
  EXPECT_EQ(exportOccupancy(g, probs).data[2 * 4 + 3], 40);
}

TEST(OccupancyExport, EmptyGridGivesEmptyMap) {
  LogOddsGrid g(0.05);
  const OccupancyGridData d = exportOccupancy(g);
  EXPECT_EQ(d.width, 0);
  EXPECT_EQ(d.height, 0);
  EXPECT_TRUE(d.data.empty());
  EXPECT_DOUBLE_EQ(d.resolution, 0.05);
}
