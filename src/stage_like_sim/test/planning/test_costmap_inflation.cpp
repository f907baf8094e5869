// Inflation as costmap_2d defines it: lethal obstacles, inscribed within the robot radius, a cost
// decaying with distance to zero at the inflation radius; unknown cells traversable, not inflating.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "grid_fixtures.h"
#include "stage_like_sim/planning/costmap_inflation.h"

using namespace stage_like_sim;  // shared geometry (Pose2D, Point2D, normalizeAngle)
using namespace stage_like_sim::planning;

TEST(CostmapInflation, CostProfileAroundOneObstacle) {
  OccupancyGrid grid = fixtures::emptyGrid(21, 21);
  grid.data[grid.geometry.index(10, 10)] = 100;
  const InflationParams params;  // r = 0.2, R = 0.4
  const Costmap cm = inflateOccupancyGrid(grid, params);
  EXPECT_EQ(cm.costAt(10, 10), kLethal);
  EXPECT_TRUE(cm.isOccupied(10, 10));
  double last_d = -1.0;
  int last_cost = kLethal + 1;
  // Walk outwards along the row: cost never increases, inscribed up to r, zero from R on.
  for (int x = 11; x < 21; ++x) {
    const double d = pointToCellDistance(cm.geometry, cm.geometry.cellCenter(x, 10), 10, 10);
    ASSERT_GT(d, last_d);
    const int c = cm.costAt(x, 10);
    EXPECT_LE(c, last_cost) << "x=" << x;
    if (d <= params.robot_radius) EXPECT_EQ(c, kInscribed) << "d=" << d;
    else if (d < params.inflation_radius) {
      EXPECT_GT(c, 0) << "d=" << d;
      EXPECT_LT(c, kInscribed) << "d=" << d;
    } else {
      EXPECT_EQ(c, 0) << "d=" << d;
    }
    last_d = d;
    last_cost = c;
  }
  EXPECT_EQ(inflatedCost(0.4, params), 0);
  EXPECT_EQ(inflatedCost(0.2001, params), kMaxInflatedCost);
  EXPECT_GT(inflatedCost(0.39, params), 0);
}

TEST(CostmapInflation, MatchesBruteForceNearestObstacle) {
  std::mt19937 rng(7);
  const InflationParams params;
  for (int trial = 0; trial < 20; ++trial) {
    const OccupancyGrid grid = fixtures::randomGrid(25, 19, 0.08, 0.2, rng);
    const Costmap cm = inflateOccupancyGrid(grid, params);
    const GridGeometry& g = grid.geometry;
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) {
        const int i = g.index(x, y);
        if (grid.data[i] >= params.occupied_threshold) {
          ASSERT_EQ(cm.cost[i], kLethal);
          continue;
        }
        double d = std::numeric_limits<double>::infinity();
        for (int oy = 0; oy < g.height; ++oy)
          for (int ox = 0; ox < g.width; ++ox)
            if (grid.data[g.index(ox, oy)] >= params.occupied_threshold)
              d = std::min(d, pointToCellDistance(g, g.cellCenter(x, y), ox, oy));
        ASSERT_EQ(cm.cost[i], std::isfinite(d) ? inflatedCost(d, params) : 0) << "cell " << x << "," << y;
        ASSERT_EQ(cm.unknown[i], grid.data[i] < 0 ? 1 : 0);
      }
  }
}

TEST(CostmapInflation, UnknownCellsDoNotInflateAndStayTraversable) {
  OccupancyGrid grid = fixtures::emptyGrid(15, 15);
  fixtures::fillRect(grid, 5, 5, 9, 9, -1);
  const Costmap cm = inflateOccupancyGrid(grid, InflationParams());
  for (std::size_t i = 0; i < cm.cost.size(); ++i) EXPECT_EQ(cm.cost[i], 0);
  EXPECT_TRUE(cm.isTraversable(7, 7));
  EXPECT_EQ(cm.unknown[cm.geometry.index(7, 7)], 1);
}

TEST(CostmapInflation, ThresholdFollowsMapServerConvention) {
  OccupancyGrid grid = fixtures::emptyGrid(3, 1);
  grid.data = {64, 65, 100};
  const Costmap cm = inflateOccupancyGrid(grid, InflationParams());
  EXPECT_FALSE(cm.isOccupied(0, 0));
  EXPECT_TRUE(cm.isOccupied(1, 0));
  EXPECT_TRUE(cm.isOccupied(2, 0));
}

TEST(CostmapInflation, RejectsMalformedGrids) {
  OccupancyGrid grid = fixtures::emptyGrid(4, 4);
  grid.data.pop_back();
  EXPECT_THROW(inflateOccupancyGrid(grid, InflationParams()), std::invalid_argument);
  OccupancyGrid empty;
  EXPECT_THROW(inflateOccupancyGrid(empty, InflationParams()), std::invalid_argument);
  OccupancyGrid bad_res = fixtures::emptyGrid(4, 4, 0.0);
  EXPECT_THROW(inflateOccupancyGrid(bad_res, InflationParams()), std::invalid_argument);
}

TEST(CostmapInflation, GrowingKeepsCellsInPlace) {
  OccupancyGrid grid = fixtures::emptyGrid(10, 8);
  grid.geometry.origin_x = -0.5;
  grid.geometry.origin_y = 0.3;
  grid.data[grid.geometry.index(3, 4)] = 100;
  const Costmap cm = inflateOccupancyGrid(grid, InflationParams());
  const Costmap big = cm.grownToInclude({{-3.0, 0.0}, {2.0, 3.5}}, 0.5);
  EXPECT_TRUE(big.contains({-3.0, 0.0}, 0.49));
  EXPECT_TRUE(big.contains({2.0, 3.5}, 0.49));
  const Point2D p = cm.geometry.cellCenter(3, 4);
  int bx, by;
  big.geometry.worldToCell(p.x, p.y, bx, by);
  EXPECT_TRUE(big.isOccupied(bx, by));
  EXPECT_EQ(big.costAt(bx + 1, by), cm.costAt(4, 4));
  int ux, uy;
  big.geometry.worldToCell(-2.9, 0.1, ux, uy);
  EXPECT_EQ(big.unknown[big.geometry.index(ux, uy)], 1);
}

TEST(CostmapInflation, PublishedValuesFollowCostmap2dTranslation) {
  OccupancyGrid grid = fixtures::emptyGrid(12, 3);
  grid.data[grid.geometry.index(0, 1)] = 100;
  grid.data[grid.geometry.index(2, 1)] = -1;   // inscribed unknown
  grid.data[grid.geometry.index(10, 1)] = -1;  // far unknown
  const Costmap cm = inflateOccupancyGrid(grid, InflationParams());
  const std::vector<int8_t> v = costmapToOccupancyValues(cm);
  const GridGeometry& g = cm.geometry;
  EXPECT_EQ(v[g.index(0, 1)], 100);
  EXPECT_EQ(v[g.index(1, 1)], 99);
  EXPECT_EQ(v[g.index(2, 1)], 99);
  EXPECT_EQ(v[g.index(10, 1)], -1);
  EXPECT_EQ(v[g.index(8, 1)], 0);
  const int inflated = v[g.index(3, 1)];  // 0.25 m from the obstacle square
  EXPECT_GE(inflated, 1);
  EXPECT_LE(inflated, 98);
  EXPECT_EQ(inflated, 1 + (97 * (cm.costAt(3, 1) - 1)) / 251);
}
