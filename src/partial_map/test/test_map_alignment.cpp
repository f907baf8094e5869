#include <cmath>

#include <gtest/gtest.h>

#include "partial_map/map_alignment.h"

using namespace partial_map;

namespace {
// World truth at 0.05 m: 4 m x 4 m, one wall along x = 2.0 m (cells x = 40).
GridMap truthWithWall() {
  GridMap g = GridMap::filled(80, 80, 0.05, 0);
  for (int y = 0; y < 80; ++y) g.set(40, y, 100);
  return g;
}
}  // namespace

TEST(MapAlignment, WallsOnTheTrueWallAreAlignedOthersNot) {
  // The map frame starts at world (0.975, 0) facing +x; map cells of 0.1 m from map x = 0.
  const MapAlignmentMeter meter(truthWithWall(), Pose2{0.975, 0.0, 0.0});
  GridMap map = GridMap::filled(30, 30, 0.1, 0);
  map.set(10, 5, 100);   // centre map x 1.05 -> world 2.025: the wall cell's centre
  map.set(12, 6, 100);   // world 2.225: 0.2 m from the wall: within two map cells, not one
  map.set(20, 7, 100);   // world 3.025: far from any wall
  const MapAlignment a = meter.measure(map);
  EXPECT_EQ(a.occupied_cells, 3u);
  EXPECT_NEAR(a.within_1_cell, 1.0 / 3, 1e-12);
  EXPECT_NEAR(a.within_2_cells, 2.0 / 3, 1e-12);
}

TEST(MapAlignment, TheStartPoseRotatesTheMapIntoTheWorld) {
  // Facing +y from world (2.0, 1.0): map +x is world +y, so map cells along map x lie on the wall.
  const MapAlignmentMeter meter(truthWithWall(), Pose2{2.025, 1.0, M_PI / 2});
  GridMap map(20, 20, 0.1, 0.0, -1.0, std::vector<int8_t>(400, 0));
  for (int x = 0; x < 15; ++x) map.set(x, 10, 100);  // map y = 0.05 -> world x = 1.975
  const MapAlignment a = meter.measure(map);
  EXPECT_EQ(a.occupied_cells, 15u);
  EXPECT_DOUBLE_EQ(a.within_1_cell, 1.0);
}

TEST(MapAlignment, CellsOffTheTruthAndEmptyMaps) {
  const MapAlignmentMeter meter(truthWithWall(), Pose2{0.0, 0.0, 0.0});
  GridMap map(10, 10, 0.1, -5.0, -5.0, std::vector<int8_t>(100, 0));  // entirely off the truth's 4 m x 4 m
  map.set(3, 3, 100);
  EXPECT_EQ(meter.measure(map).occupied_cells, 1u);
  EXPECT_EQ(meter.measure(map).within_2_cells, 0.0);
  EXPECT_EQ(meter.measure(GridMap()).occupied_cells, 0u);
}
