#include <gtest/gtest.h>

#include <cmath>

#include "stage_like_sim/slam_evaluation/map_alignment.h"

using namespace stage_like_sim;
using namespace stage_like_sim::slam_evaluation;

namespace {

// 4 m x 4 m at 0.05 m, origin (0, 0), a true wall along x = 2.0 (one cell wide: x in [2.0, 2.05)).
GridMap truthWithWall() {
  GridMap g(80, 80, 0.05, {0.0, 0.0});
  for (int y = 0; y < 80; ++y) g.set(40, y, true);
  return g;
}

// A 0.1 m map of 20 x 20 cells whose origin (map frame) is at (-1, -1).
slam::OccupancyGridData emptyMap() {
  slam::OccupancyGridData m;
  m.width = 20;
  m.height = 20;
  m.resolution = 0.1;
  m.origin_x = -1.0;
  m.origin_y = -1.0;
  m.data.assign(400, 0);
  return m;
}

void occupy(slam::OccupancyGridData* m, int x, int y) { m->data[static_cast<std::size_t>(y) * m->width + x] = 100; }

}  // namespace

// Map cell x = 10 has its centre at map x = 0.05; with the start at (1.975, 2) that is world x = 2.025,
// on the true wall. Cell 11 is 0.1 m (one map cell) off, cell 12 two, cell 14 four.
TEST(SlamMapAlignment, CellsOnTheTrueWallAreAlignedOthersNot) {
  slam::OccupancyGridData map = emptyMap();
  for (int x : {10, 11, 12, 14}) occupy(&map, x, 10);
  map.data[0] = 99;  // not occupied: only 100 counts
  const MapAlignment a = measureMapAlignment(map, truthWithWall(), Pose2D{1.975, 2.0, 0.0});
  EXPECT_EQ(a.occupied, 4u);
  EXPECT_EQ(a.within1, 2u);
  EXPECT_EQ(a.within2, 3u);
  EXPECT_EQ(a.outside, 0u);
  EXPECT_EQ(mapAlignmentJson(a), "{\"occupied_cells\": 4, \"within_1_cell\": 0.5, \"within_2_cells\": 0.75}");
}

// The start's rotation takes the map into the world: a wall along the map's x axis lies on the
// true wall (along y) when the map frame is turned by 90 degrees; `fit` moves the map first.
TEST(SlamMapAlignment, StartAndFitMoveTheMapIntoTheWorld) {
  slam::OccupancyGridData map = emptyMap();
  for (int x = 0; x < 20; ++x) occupy(&map, x, 10);  // centres at map y = 0.05
  const GridMap truth = truthWithWall();
  EXPECT_EQ(measureMapAlignment(map, truth, Pose2D{2.075, 2.0, M_PI / 2}).within1, 20u);
  // Unrotated, the map's wall crosses the true one: only the two cells next to the crossing are aligned.
  EXPECT_EQ(measureMapAlignment(map, truth, Pose2D{2.025, 2.0, 0.0}).within1, 2u);
  // The fit's quarter turn and offset put the same map onto the wall from an unrotated start.
  EXPECT_EQ(measureMapAlignment(map, truth, Pose2D{2.0, 2.0, 0.0}, Pose2D{0.075, 0.0, M_PI / 2}).within1, 20u);
}

TEST(SlamMapAlignment, CellsOffTheTruthAreMisalignedAndNothingOccupiedIsZero) {
  slam::OccupancyGridData map = emptyMap();
  occupy(&map, 0, 0);  // world (-4.95, -4.95): off the truth grid
  const MapAlignment off = measureMapAlignment(map, truthWithWall(), Pose2D{-4.0, -4.0, 0.0});
  EXPECT_EQ(off.occupied, 1u);
  EXPECT_EQ(off.within2, 0u);
  EXPECT_EQ(off.outside, 1u);
  EXPECT_EQ(mapAlignmentJson(MapAlignment{}), "{\"occupied_cells\": 0, \"within_1_cell\": 0, \"within_2_cells\": 0}");
}
