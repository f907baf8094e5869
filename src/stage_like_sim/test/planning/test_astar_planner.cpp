// A* (8-connected, octile heuristic) returns optimal paths: compared with a brute-force O(N^2)
// Dijkstra over the same step costs on many small random grids.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "grid_fixtures.h"
#include "stage_like_sim/planning/astar_planner.h"

using namespace stage_like_sim;  // shared geometry (Pose2D, Point2D, normalizeAngle)
using namespace stage_like_sim::planning;

namespace {
const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

bool passable(const Costmap& cm, int x, int y) { return cm.geometry.inBounds(x, y) && cm.isTraversable(x, y); }

bool stepAllowed(const Costmap& cm, int x, int y, int k) {
  const int nx = x + kDx[k], ny = y + kDy[k];
  if (!passable(cm, nx, ny)) return false;
  return k < 4 || (passable(cm, nx, y) && passable(cm, x, ny));
}

// Textbook Dijkstra: pick the unsettled node of least distance by scanning all nodes.
double bruteForceDijkstra(const Costmap& cm, const AStarPlanner& weights, int sx, int sy, int gx, int gy) {
  const GridGeometry& g = cm.geometry;
  std::vector<double> dist(g.size(), std::numeric_limits<double>::infinity());
  std::vector<bool> done(g.size(), false);
  dist[g.index(sx, sy)] = 0.0;
  for (;;) {
    int best = -1;
    for (std::size_t i = 0; i < g.size(); ++i)
      if (!done[i] && std::isfinite(dist[i]) && (best < 0 || dist[i] < dist[best])) best = static_cast<int>(i);
    if (best < 0) return std::numeric_limits<double>::infinity();
    if (best == g.index(gx, gy)) return dist[best];
    done[best] = true;
    const int x = best % g.width, y = best / g.width;
    for (int k = 0; k < 8; ++k) {
      if (!stepAllowed(cm, x, y, k)) continue;
      const int ni = g.index(x + kDx[k], y + kDy[k]);
      const double len = k < 4 ? 1.0 : std::sqrt(2.0);
      dist[ni] = std::min(dist[ni], dist[best] + len * weights.cellWeight(cm, ni));
    }
  }
}
}  // namespace

TEST(AStarPlanner, OptimalAgainstBruteForceDijkstra) {
  std::mt19937 rng(42);
  AStarParams params;
  params.start_escape_radius = 0.0;  // plain search, same passability as the reference
  AStarPlanner astar(params);
  int found = 0, unreachable = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int w = 8 + trial % 13, h = 6 + trial % 9;
    InflationParams inflation;
    inflation.robot_radius = trial % 3 == 0 ? 0.0 : 0.05;  // keep small grids passable
    inflation.inflation_radius = 0.3;
    const Costmap cm = inflateOccupancyGrid(fixtures::randomGrid(w, h, 0.12 + 0.1 * (trial % 3), 0.15, rng), inflation);
    std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1);
    int sx, sy, gx, gy;
    do { sx = ux(rng); sy = uy(rng); } while (!cm.isTraversable(sx, sy));
    do { gx = ux(rng); gy = uy(rng); } while (!cm.isTraversable(gx, gy));
    const double reference = bruteForceDijkstra(cm, astar, sx, sy, gx, gy);
    const PlanResult r = astar.plan(cm, sx, sy, gx, gy);
    ASSERT_EQ(r.found, std::isfinite(reference)) << "trial " << trial;
    if (!r.found) {
      ++unreachable;
      continue;
    }
    ++found;
    EXPECT_NEAR(r.cost, reference, 1e-4 * std::max(1.0, reference)) << "trial " << trial;
    // The path itself is a chain of allowed steps whose cost is the reported one.
    ASSERT_EQ(r.cells.front(), cm.geometry.index(sx, sy));
    ASSERT_EQ(r.cells.back(), cm.geometry.index(gx, gy));
    double cost = 0.0;
    for (std::size_t i = 1; i < r.cells.size(); ++i) {
      const int x = r.cells[i - 1] % w, y = r.cells[i - 1] / w;
      const int nx = r.cells[i] % w, ny = r.cells[i] / w;
      int k = 0;
      while (k < 8 && !(x + kDx[k] == nx && y + kDy[k] == ny)) ++k;
      ASSERT_LT(k, 8) << "non-adjacent cells in path";
      ASSERT_TRUE(stepAllowed(cm, x, y, k));
      cost += (k < 4 ? 1.0 : std::sqrt(2.0)) * astar.cellWeight(cm, r.cells[i]);
    }
    EXPECT_NEAR(cost, r.cost, 1e-3);
  }
  // The random set exercises both outcomes.
  EXPECT_GT(found, 50);
  EXPECT_GT(unreachable, 5);
}

TEST(AStarPlanner, KeepsToTheMiddleOfACorridor) {
  // A 1.2 m wide corridor (12 free cells between walls), 4 m long.
  OccupancyGrid grid = fixtures::emptyGrid(40, 14);
  fixtures::fillRect(grid, 0, 0, 39, 0);
  fixtures::fillRect(grid, 0, 13, 39, 13);
  const Costmap cm = inflateOccupancyGrid(grid, InflationParams());
  AStarPlanner astar;
  const PlanResult r = astar.plan(cm, 2, 3, 37, 10);
  ASSERT_TRUE(r.found);
  // Away from the ends, the path stays in the zero-cost band (>= 0.4 m from both walls).
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    const int x = r.cells[i] % 40, y = r.cells[i] / 40;
    if (x > 12 && x < 27) {
      EXPECT_GE(y, 5) << "x=" << x;
      EXPECT_LE(y, 8) << "x=" << x;
    }
  }
}

TEST(AStarPlanner, NoPathIntoAClosedRoom) {
  OccupancyGrid grid = fixtures::emptyGrid(30, 20);
  fixtures::fillRect(grid, 15, 0, 15, 19);  // a wall splitting the map
  const Costmap cm = inflateOccupancyGrid(grid, InflationParams());
  AStarPlanner astar;
  EXPECT_FALSE(astar.plan(cm, 3, 10, 25, 10).found);
  // Unknown space is traversable: replacing the wall's middle by unknown opens it.
  fixtures::fillRect(grid, 15, 6, 15, 14, -1);
  EXPECT_TRUE(astar.plan(inflateOccupancyGrid(grid, InflationParams()), 3, 10, 25, 10).found);
}

TEST(AStarPlanner, StartEscapesTheInscribedZone) {
  OccupancyGrid grid = fixtures::emptyGrid(20, 20);
  fixtures::fillRect(grid, 0, 0, 19, 0);
  const Costmap cm = inflateOccupancyGrid(grid, InflationParams());
  ASSERT_EQ(cm.costAt(10, 1), kInscribed);  // the robot was pushed next to the wall
  AStarParams strict;
  strict.start_escape_radius = 0.0;
  EXPECT_FALSE(AStarPlanner(strict).plan(cm, 10, 1, 10, 15).found);
  EXPECT_TRUE(AStarPlanner().plan(cm, 10, 1, 10, 15).found);
}

TEST(AStarPlanner, RepeatedCallsReuseBuffersCorrectly) {
  std::mt19937 rng(3);
  const Costmap cm = inflateOccupancyGrid(fixtures::randomGrid(30, 30, 0.1, 0.1, rng), InflationParams());
  AStarPlanner astar;
  const PlanResult a = astar.plan(cm, 0, 0, 29, 29);
  for (int i = 0; i < 5; ++i) astar.plan(cm, 29, 0, 0, 29);
  const PlanResult b = astar.plan(cm, 0, 0, 29, 29);
  EXPECT_EQ(a.found, b.found);
  EXPECT_EQ(a.cells, b.cells);
}
