#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "stage_like_sim/geometry/grid_traversal.h"

using namespace stage_like_sim;

namespace {
// True when the segment crosses the open square of cell c (positive-length overlap), by clipping
// the segment against the square (Liang-Barsky).
bool segmentCrossesCell(double x0, double y0, double x1, double y1, const CellIndex& c, double res) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = x1 - x0, dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - c.x * res, (c.x + 1) * res - x0, y0 - c.y * res, (c.y + 1) * res - y0};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return t1 - t0 > 1e-9;
}
}  // namespace

TEST(GridRayTraversal, HorizontalSegmentVisitsEveryCellInOrder) {
  const auto cells = cellsOnSegment(0.05, 0.05, 0.95, 0.05, 0.1);
  ASSERT_EQ(cells.size(), 10u);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(cells[i].x, i);
    EXPECT_EQ(cells[i].y, 0);
  }
}

TEST(GridRayTraversal, NegativeDirectionAndNegativeCoordinates) {
  const auto cells = cellsOnSegment(0.05, -0.05, -0.25, -0.05, 0.1);
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells.front().x, 0);
  EXPECT_EQ(cells.back().x, -3);
  for (const auto& c : cells) EXPECT_EQ(c.y, -1);
}

TEST(GridRayTraversal, SingleCellSegment) {
  const auto cells = cellsOnSegment(0.01, 0.02, 0.08, 0.07, 0.1);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].x, 0);
  EXPECT_EQ(cells[0].y, 0);
}

// The traversal is exact: it returns exactly the cells the segment crosses, from start to end,
// as a 4-connected chain (compared with an independent segment/square clipping test).
TEST(GridRayTraversal, MatchesExactClippingOnRandomSegments) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  const double res = 0.1;
  for (int trial = 0; trial < 500; ++trial) {
    const double x0 = coord(rng), y0 = coord(rng), x1 = coord(rng), y1 = coord(rng);
    const auto cells = cellsOnSegment(x0, y0, x1, y1, res);
    ASSERT_FALSE(cells.empty());
    EXPECT_EQ(cells.front().x, static_cast<int>(std::floor(x0 / res)));
    EXPECT_EQ(cells.front().y, static_cast<int>(std::floor(y0 / res)));
    EXPECT_EQ(cells.back().x, static_cast<int>(std::floor(x1 / res)));
    EXPECT_EQ(cells.back().y, static_cast<int>(std::floor(y1 / res)));
    std::set<std::pair<int, int>> visited;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      visited.insert({cells[i].x, cells[i].y});
      if (i > 0) EXPECT_EQ(std::abs(cells[i].x - cells[i - 1].x) + std::abs(cells[i].y - cells[i - 1].y), 1);
    }
    EXPECT_EQ(visited.size(), cells.size()) << "a cell was visited twice";
    std::set<std::pair<int, int>> expected;
    const int xa = static_cast<int>(std::floor(std::min(x0, x1) / res)) - 1;
    const int xb = static_cast<int>(std::floor(std::max(x0, x1) / res)) + 1;
    const int ya = static_cast<int>(std::floor(std::min(y0, y1) / res)) - 1;
    const int yb = static_cast<int>(std::floor(std::max(y0, y1) / res)) + 1;
    for (int x = xa; x <= xb; ++x)
      for (int y = ya; y <= yb; ++y)
        if (segmentCrossesCell(x0, y0, x1, y1, CellIndex{x, y}, res)) expected.insert({x, y});
    EXPECT_EQ(visited, expected) << "segment (" << x0 << "," << y0 << ")-(" << x1 << "," << y1 << ")";
  }
}
