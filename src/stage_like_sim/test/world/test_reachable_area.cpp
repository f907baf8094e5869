// Reachable free cells with the robot footprint (the exploration ground truth).
#include <gtest/gtest.h>

#include "stage_like_sim/world/distance_transform.h"
#include "stage_like_sim/world/reachable_area.h"
#include "stage_like_sim/world/world_loader.h"
#include "test_helpers.h"

using namespace stage_like_sim;

static const std::string kFixtures = FIXTURE_DIR;

TEST(DistanceTransform, MatchesBruteForce) {
  const int w = 23, h = 17;
  std::vector<uint8_t> seeds(w * h, 0);
  seeds[3 * w + 4] = seeds[10 * w + 20] = seeds[16 * w + 0] = 1;
  const auto d = squaredDistanceTransform(seeds, w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double best = 1e30;
      for (int sy = 0; sy < h; ++sy)
        for (int sx = 0; sx < w; ++sx)
          if (seeds[sy * w + sx]) best = std::min(best, double((x - sx) * (x - sx) + (y - sy) * (y - sy)));
      ASSERT_FLOAT_EQ(d[y * w + x], static_cast<float>(best)) << x << " " << y;
    }
}

// Two 2 m x 2 m rooms of 5 cm cells (walls 1 cell) joined by a gap of `gap_cells` cells.
static GridMap twoRooms(int gap_cells) {
  const int w = 83, h = 42;
  GridMap g(w, h, 0.05, {0.0, 0.0});
  for (int x = 0; x < w; ++x) g.set(x, 0, true), g.set(x, h - 1, true);
  for (int y = 0; y < h; ++y) g.set(0, y, true), g.set(w - 1, y, true), g.set(41, y, true);
  for (int y = 21 - gap_cells / 2; y < 21 - gap_cells / 2 + gap_cells; ++y) g.set(41, y, false);
  return g;
}

TEST(ReachableArea, WideDoorJoinsTheRoomsNarrowDoorDoesNot) {
  // Free interior: 40 x 40 cells per room = 4 m^2 each.
  const ReachableArea wide = computeReachableArea(twoRooms(16), 1.0, 1.0, 0.2);  // 0.8 m door
  const ReachableArea narrow = computeReachableArea(twoRooms(6), 1.0, 1.0, 0.2);  // 0.3 m < 2r
  // A room has 40 x 40 free cells; in each concave corner the disc (4 cells) misses
  // the 8 cells of the 4 x 4 corner block farther than 4 cells from the nearest
  // reachable centre (5, 5). The wide door adds its 16 cells.
  // The narrow gap lets the body reach a couple of cells of the door.
  EXPECT_GE(narrow.reachable_cells, 1600u - 4 * 8);
  EXPECT_LE(narrow.reachable_cells, 1600u - 4 * 8 + 6);
  EXPECT_EQ(wide.reachable_cells, 2 * (1600u - 4 * 8) + 16);
  EXPECT_NEAR(narrow.area_m2, narrow.reachable_cells * 0.0025, 1e-9);
  const GridMap g = twoRooms(6);
  EXPECT_EQ(narrow.cells[g.index(60, 20)], ReachableArea::Unreachable);
  EXPECT_EQ(narrow.cells[g.index(41, 5)], ReachableArea::Obstacle);
  EXPECT_EQ(narrow.cells[g.index(1, 20)], ReachableArea::Reachable);    // along a wall: swept by the body
  EXPECT_EQ(narrow.cells[g.index(1, 1)], ReachableArea::Unreachable);   // deep in a corner: the disc misses it
}

TEST(ReachableArea, FixtureWorldArea) {
  const LoadedWorld w = loadWorld(kFixtures + "/simple.world", WorldLoadOptions{});
  const ReachableArea ra = computeReachableArea(w.grid, w.start.x, w.start.y, 0.2);
  // Interior 19.6 m x 11.6 m minus the 0.4 m x 10.6 m dividing wall, the
  // 9.6 m x 0.2 m short wall and the closed room above it (9.6 m x 2.8 m):
  // 227.36 - 4.24 - 1.92 - 26.88 = 194.32 m^2, less the concave corners
  // (8 of them) that a 0.2 m disc cannot sweep.
  EXPECT_LT(ra.area_m2, 194.32 + 1e-6);
  EXPECT_GT(ra.area_m2, 194.32 - 8 * 0.02 - 1e-6);
  EXPECT_EQ(ra.cells[w.grid.index(w.grid.cellX(5.0), w.grid.cellY(4.0))], ReachableArea::Unreachable);
  EXPECT_EQ(ra.cells[w.grid.index(w.grid.cellX(0.0), w.grid.cellY(0.0))], ReachableArea::Reachable);  // door
}
