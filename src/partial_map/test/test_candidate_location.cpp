#include <gtest/gtest.h>

#include "partial_map/candidate_location.h"
#include "partial_map/frontier_detection.h"
#include "ascii_grid.h"

using namespace partial_map;

TEST(CandidateLocation, MiddleOfAStraightFrontier) {
  std::vector<Cell> cells;
  for (int y = 10; y >= 4; --y) cells.push_back({3, y});  // 7 cells, any order
  EXPECT_EQ(middlePoint(cells), (Cell{3, 7}));
}

TEST(CandidateLocation, OrderOfCellsDoesNotMatter) {
  std::vector<Cell> cells = {{5, 2}, {1, 2}, {3, 2}, {2, 2}, {4, 2}};
  EXPECT_EQ(middlePoint(cells), (Cell{3, 2}));
}

TEST(CandidateLocation, MiddleAlongAnLShapedFrontier) {
  // 8 cells along x then 2 up; 8-adjacency cuts the corner, so the chain is (0..6, 0), (7, 1),
  // (7, 2): 9 cells whose middle is (4, 0) from either end.
  std::vector<Cell> cells;
  for (int x = 0; x < 8; ++x) cells.push_back({x, 0});
  for (int y = 1; y < 3; ++y) cells.push_back({7, y});
  EXPECT_EQ(middlePoint(cells), (Cell{4, 0}));
}

TEST(CandidateLocation, DiagonalFrontier) {
  std::vector<Cell> cells = {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}};
  EXPECT_EQ(middlePoint(cells), (Cell{2, 2}));
}

TEST(CandidateLocation, DetectFrontiersFillsTheCandidate) {
  const std::vector<std::string> rows = {
      "#######",
      "#.....?",
      "#.....?",
      "#.....?",
      "#.....?",
      "#.....?",
      "#######",
  };
  const GridMap g = asciiGrid(rows);
  const auto f = detectFrontiers(g, at(rows, 1, 1), FrontierParams{1});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].candidate, at(rows, 5, 3));
  EXPECT_EQ(middlePoint({{7, 7}}), (Cell{7, 7}));
}
