#include <gtest/gtest.h>

#include <vector>

#include "stage_like_sim/world/ground_truth_raster.h"

using namespace stage_like_sim;

namespace {

// A grid whose reachable classes are given row by row from the bottom: 'r' reachable, '#' obstacle,
// 'u' unreachable free.
void classes(const std::vector<std::string>& rows_bottom_first, GridMap* grid, ReachableArea* ra) {
  const int h = static_cast<int>(rows_bottom_first.size()), w = static_cast<int>(rows_bottom_first[0].size());
  *grid = GridMap(w, h, 0.05, {1.0, -2.0});
  ra->cells.assign(static_cast<std::size_t>(w) * h, ReachableArea::Unreachable);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const char c = rows_bottom_first[y][x];
      ra->cells[grid->index(x, y)] = c == 'r' ? ReachableArea::Reachable : c == '#' ? ReachableArea::Obstacle
                                                                                     : ReachableArea::Unreachable;
      grid->set(x, y, c == '#');
    }
}

}  // namespace

TEST(GroundTruthRaster, AtTheGridResolutionEachCellKeepsItsClass) {
  GridMap g;
  ReachableArea ra;
  classes({"r#u", "uur"}, &g, &ra);
  const GroundTruthRaster r = groundTruthRaster(g, ra, 0.05);
  EXPECT_EQ(r.width, 3);
  EXPECT_EQ(r.height, 2);
  EXPECT_DOUBLE_EQ(r.resolution, 0.05);
  EXPECT_DOUBLE_EQ(r.origin.x, 1.0);
  EXPECT_DOUBLE_EQ(r.origin.y, -2.0);
  EXPECT_EQ(r.data, (std::vector<std::int8_t>{0, 100, -1, -1, -1, 0}));
  EXPECT_EQ(groundTruthRaster(g, ra, 0.01).data, r.data);  // finer than the grid: the grid's own
}

// Blocks of 2 x 2 (0.1 m from 0.05 m): the majority wins, ties go to reachable, then to obstacle; the
// edge blocks of an odd-sized grid are the cells that are left.
TEST(GroundTruthRaster, BlocksTakeTheirMajorityWithTiesToReachableThenObstacle) {
  GridMap g;
  ReachableArea ra;
  classes({"r###uu#", "r##uuu#", "#uu###r"}, &g, &ra);
  const GroundTruthRaster r = groundTruthRaster(g, ra, 0.1);
  EXPECT_EQ(r.width, 4);
  EXPECT_EQ(r.height, 2);
  EXPECT_DOUBLE_EQ(r.resolution, 0.1);
  // Bottom blocks: {r#,r#} tie r/# -> 0; {##,#u} -> 100; {uu,uu} -> -1; {#,#} -> 100.
  // Top blocks (one row): {#u} tie #/u -> 100; {u#} -> 100; {##} -> 100; {r} -> 0.
  EXPECT_EQ(r.data, (std::vector<std::int8_t>{0, 100, -1, 100, 100, 100, 100, 0}));
}

// The walls /simulator/map_alignment measures against: the obstacle cells only (unreachable free
// space is not a wall), with the raster's geometry.
TEST(GroundTruthRaster, ObstacleGridHoldsTheObstacleCellsOnly) {
  GridMap g;
  ReachableArea ra;
  classes({"r###uu#", "r##uuu#", "#uu###r"}, &g, &ra);
  const GroundTruthRaster r = groundTruthRaster(g, ra, 0.1);
  const GridMap o = obstacleGrid(r);
  EXPECT_EQ(o.width(), r.width);
  EXPECT_EQ(o.height(), r.height);
  EXPECT_DOUBLE_EQ(o.resolution(), 0.1);
  EXPECT_DOUBLE_EQ(o.origin().x, 1.0);
  EXPECT_DOUBLE_EQ(o.origin().y, -2.0);
  EXPECT_EQ(o.cells(), (std::vector<std::uint8_t>{0, 1, 0, 1, 1, 1, 1, 0}));
}
