#include <gtest/gtest.h>

#include "ascii_grid.h"
#include "partial_map/frontier_detection.h"

using namespace partial_map;

// A room open to the unknown on its right, plus a walled-off pocket (free, touching unknown)
// the robot cannot reach through free cells.
const std::vector<std::string> kRoom = {
    "##########",
    "#....#..??",
    "#....#..??",
    "#....#####",
    "#........?",
    "#........?",
    "#........?",
    "##########",
};

TEST(FrontierDetection, EdgeCellsAreFreeCellsNextToUnknown) {
  const GridMap g = asciiGrid(kRoom);
  EXPECT_TRUE(isEdgeCell(g, 8, at(kRoom, 8, 4).y));
  EXPECT_FALSE(isEdgeCell(g, 7, at(kRoom, 7, 4).y));   // free, but no unknown 4-neighbour
  EXPECT_FALSE(isEdgeCell(g, 9, at(kRoom, 9, 4).y));   // unknown itself
  EXPECT_FALSE(isEdgeCell(g, 0, at(kRoom, 0, 4).y));   // wall
}

TEST(FrontierDetection, UnreachablePocketYieldsNoFrontier) {
  const GridMap g = asciiGrid(kRoom);
  const auto frontiers = detectFrontiers(g, at(kRoom, 2, 5), FrontierParams{1});
  ASSERT_EQ(frontiers.size(), 1u);
  EXPECT_EQ(frontiers[0].cells.size(), 3u);
  for (const Cell& c : frontiers[0].cells) EXPECT_EQ(c.x, 8);
  // From inside the pocket, only the pocket's frontier is found.
  const auto from_pocket = detectFrontiers(g, at(kRoom, 6, 1), FrontierParams{1});
  ASSERT_EQ(from_pocket.size(), 1u);
  EXPECT_EQ(from_pocket[0].cells.size(), 2u);
  for (const Cell& c : from_pocket[0].cells) EXPECT_EQ(c.x, 7);
}

TEST(FrontierDetection, ReachabilityIsFourConnected) {
  // The only link between the two halves is diagonal: not a 4-connected path.
  const std::vector<std::string> rows = {
      "#####",
      "#..##",
      "#..##",
      "###.?",
      "#####",
  };
  const GridMap g = asciiGrid(rows);
  EXPECT_TRUE(detectFrontiers(g, at(rows, 1, 1), FrontierParams{1}).empty());
  EXPECT_EQ(detectFrontiers(g, at(rows, 3, 3), FrontierParams{1}).size(), 1u);
}

TEST(FrontierDetection, SeparateOpeningsAreSeparateFrontiersAndMinSizeFilters) {
  const std::vector<std::string> rows = {
      "#??#######",
      "#........?",
      "#........#",
      "#........?",
      "#........?",
      "#........?",
      "##########",
  };
  const GridMap g = asciiGrid(rows);
  const auto all = detectFrontiers(g, at(rows, 4, 3), FrontierParams{1});
  ASSERT_EQ(all.size(), 3u);  // top opening (2 cells), right top (1), right bottom (3)
  std::vector<std::size_t> sizes;
  for (const auto& f : all) sizes.push_back(f.cells.size());
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{1, 2, 3}));
  for (std::size_t k = 0; k < all.size(); ++k) EXPECT_EQ(all[k].id, static_cast<int>(k));
  EXPECT_EQ(detectFrontiers(g, at(rows, 4, 3), FrontierParams{2}).size(), 2u);
  EXPECT_EQ(detectFrontiers(g, at(rows, 4, 3), FrontierParams{3}).size(), 1u);
}

TEST(FrontierDetection, ExcludedCellsAreRemoved) {
  const GridMap g = asciiGrid(kRoom);
  const auto none = detectFrontiers(g, at(kRoom, 2, 5), FrontierParams{1}, [](const Cell& c) { return c.x == 8; });
  EXPECT_TRUE(none.empty());
}

TEST(FrontierDetection, RobotOnAnOccupiedCellGivesNothing) {
  const GridMap g = asciiGrid(kRoom);
  EXPECT_TRUE(detectFrontiers(g, at(kRoom, 0, 0), FrontierParams{1}).empty());
  EXPECT_TRUE(detectFrontiers(g, {-3, 50}, FrontierParams{1}).empty());
}

TEST(FrontierDetection, NearestFreeCellRecoversANoisyRobotCell) {
  const GridMap g = asciiGrid(kRoom);
  Cell out;
  ASSERT_TRUE(g.nearestFreeCell(at(kRoom, 0, 5), 2, &out));
  EXPECT_EQ(out, at(kRoom, 1, 5));
  EXPECT_FALSE(GridMap::filled(4, 4, 0.1, 100).nearestFreeCell({1, 1}, 3, &out));
}
