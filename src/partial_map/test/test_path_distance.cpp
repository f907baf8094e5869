#include <cmath>

#include <gtest/gtest.h>

#include "ascii_grid.h"
#include "partial_map/path_distance.h"

using namespace partial_map;

CostmapParams noInflation() {
  CostmapParams p;
  p.robot_radius = 0.0;
  p.inflation_radius = 0.0;
  return p;
}

TEST(PathDistance, StraightAndDiagonalSteps) {
  const GridMap g = GridMap::filled(10, 10, 0.1, 0);
  const PathDistanceField f(g, {0, 0}, noInflation());
  EXPECT_NEAR(f.distanceTo({5, 0}), 0.5, 1e-9);
  EXPECT_NEAR(f.distanceTo({3, 3}), 3 * 0.1 * std::sqrt(2.0), 1e-9);
  EXPECT_TRUE(std::isinf(f.distanceTo({20, 0})));
}

TEST(PathDistance, DetoursAroundWallsAndUnknownIsNotTraversed) {
  const std::vector<std::string> rows = {
      ".....",
      ".###.",
      ".#?#.",
      ".#.#.",
      ".....",
  };
  const GridMap g = asciiGrid(rows);
  const PathDistanceField f(g, at(rows, 0, 4), noInflation());
  // Into the U-shaped pocket from below: two cells along the bottom row, then up one cell (no
  // diagonal step past the wall corner).
  EXPECT_NEAR(f.distanceTo(at(rows, 2, 3)), 0.3, 1e-9);
  EXPECT_TRUE(std::isinf(f.distanceTo(at(rows, 2, 2))));  // unknown
  EXPECT_TRUE(std::isinf(PathDistanceField(g, at(rows, 1, 1), noInflation()).distanceTo(at(rows, 0, 0))));
}

TEST(PathDistance, InflationMakesWallHuggingPathsCostlier) {
  const GridMap open = GridMap::filled(30, 11, 0.1, 0);
  std::vector<int8_t> data = open.data();
  for (int x = 0; x < 30; ++x) data[x] = 100;  // wall along y = 0
  const GridMap walled(30, 11, 0.1, 0.0, 0.0, data);
  CostmapParams p;  // 0.2 m robot, 0.4 m inflation
  const PathDistanceField near_wall(walled, {0, 1}, p);
  const PathDistanceField far_from_wall(walled, {0, 8}, p);
  // 2.9 m along x: close to the wall the path climbs into the free band first, so it costs more.
  EXPECT_GT(near_wall.distanceTo({29, 1}), 2.9 + 1e-6);
  EXPECT_NEAR(far_from_wall.distanceTo({29, 8}), 2.9, 1e-9);
  const auto od = obstacleDistance(walled, 1.0);
  EXPECT_DOUBLE_EQ(od[walled.index(5, 0)], 0.0);
  EXPECT_NEAR(od[walled.index(5, 3)], 0.3, 1e-9);
}
