// Exact grid ray casting against hand-computed distances and a brute-force reference.
#include <gtest/gtest.h>

#include <random>

#include "stage_like_sim/world/ray_casting.h"
#include "stage_like_sim/world/disc_collision.h"
#include "stage_like_sim/world/laser_model.h"
#include "test_helpers.h"

using namespace stage_like_sim;

// 10 x 10 cells of 0.1 m; a wall in column 7 (x in [0.7, 0.8]) and row 8 (y in [0.8, 0.9]).
static GridMap room() {
  return test_helpers::gridFromAscii({"..........",
                                      "########..",
                                      ".......#..",
                                      ".......#..",
                                      ".......#..",
                                      ".......#..",
                                      ".......#..",
                                      ".......#..",
                                      ".......#..",
                                      ".......#.."},
                                     0.1);
}

TEST(RayCasting, HandComputedDistances) {
  const GridMap g = room();
  EXPECT_NEAR(castRay(g, 0.25, 0.35, 0.0, 10.0), 0.45, 1e-9);           // straight to x = 0.7
  EXPECT_NEAR(castRay(g, 0.25, 0.35, M_PI / 2, 10.0), 0.45, 1e-9);      // straight up to y = 0.8
  EXPECT_NEAR(castRay(g, 0.3, 0.3, M_PI / 4, 10.0), 0.4 * M_SQRT2, 1e-9);  // diagonal into the corner cell (0.7, 0.7)
  // 30 degrees from (0.1, 0.1): reaches x = 0.7 at t = 0.6/cos30 with y = 0.1 + 0.6 tan30 = 0.446 < 0.8.
  EXPECT_NEAR(castRay(g, 0.1, 0.1, M_PI / 6, 10.0), 0.6 / std::cos(M_PI / 6), 1e-9);
  // 60 degrees: reaches y = 0.8 first (x = 0.1 + 0.7 / tan60 = 0.504 < 0.7).
  EXPECT_NEAR(castRay(g, 0.1, 0.1, M_PI / 3, 10.0), 0.7 / std::sin(M_PI / 3), 1e-9);
  EXPECT_TRUE(std::isinf(castRay(g, 0.25, 0.35, M_PI, 10.0)));          // leaves the grid through x = 0
  EXPECT_TRUE(std::isinf(castRay(g, 0.25, 0.35, 0.0, 0.44)));           // wall beyond max range
  EXPECT_NEAR(castRay(g, 0.25, 0.35, 0.0, 0.45), 0.45, 1e-9);           // exactly at max range
  EXPECT_DOUBLE_EQ(castRay(g, 0.75, 0.35, 0.0, 10.0), 0.0);             // starting inside a wall
  EXPECT_NEAR(castRay(g, 0.95, 0.35, M_PI, 10.0), 0.15, 1e-9);          // from the other side
}

TEST(RayCasting, RayAlongACellBoundaryStillHitsTheWall) {
  const GridMap g = room();
  EXPECT_NEAR(castRay(g, 0.2, 0.5, 0.0, 10.0), 0.5, 1e-9);  // y = 0.5 exactly on a boundary
}

TEST(RayCasting, NeverFartherThanBruteForceSampling) {
  // Sampling every 1 mm can only overshoot the exact entry point, by less than a step.
  const GridMap g = room();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(0.01, 0.69), ang(-M_PI, M_PI);
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const double x = pos(rng), y = pos(rng), a = ang(rng);
    const double exact = castRay(g, x, y, a, 5.0);
    double sampled = std::numeric_limits<double>::infinity();
    for (double t = 0; t <= 5.0; t += 0.001) {
      const int ix = g.cellX(x + t * std::cos(a)), iy = g.cellY(y + t * std::sin(a));
      if (!g.inside(ix, iy)) break;
      if (g.occupied(ix, iy)) {
        sampled = t;
        break;
      }
    }
    if (std::isinf(sampled)) {
      EXPECT_TRUE(std::isinf(exact) || exact > 4.99) << x << " " << y << " " << a;
      continue;
    }
    ++hits;
    EXPECT_LE(exact, sampled + 1e-9);
    EXPECT_GT(exact, sampled - 0.0011);
  }
  EXPECT_GT(hits, 500);
}

TEST(RayCasting, TraversalVisitsEveryCrossedCellInOrder) {
  GridMap g(5, 5, 1.0, {0.0, 0.0});
  std::vector<std::pair<int, int>> cells;
  traverseGrid(g, 0.5, 0.5, 2 / std::sqrt(5.0), 1 / std::sqrt(5.0), 10.0, [&](int x, int y, double) {
    cells.push_back({x, y});
    return true;
  });
  // From (0.5, 0.5) with slope 1/2: crosses x=1 at y=0.75, y=1 at x=1.5, x=2 at y=1.25, x=3 at 1.75, y=2 at 3.5...
  const std::vector<std::pair<int, int>> want = {{0, 0}, {1, 0}, {1, 1}, {2, 1}, {3, 1}, {3, 2}, {4, 2}};
  EXPECT_EQ(cells, want);
}

TEST(LaserModel, StageConventionsAndNoise) {
  const GridMap g = room();
  LaserConfig c;
  c.range_min = 0.05;
  c.range_max = 0.5;
  c.fov = M_PI;
  c.samples = 3;  // -90, 0, +90 degrees
  c.noise_sigma = 0.0;
  c.mount = {0.05, 0.0, 0.0};
  LaserModel laser(c);
  std::mt19937_64 rng(1);
  std::vector<float> r;
  laser.scan(g, {0.2, 0.35, 0.0}, rng, r);  // laser at (0.25, 0.35)
  ASSERT_EQ(r.size(), 3u);
  EXPECT_FLOAT_EQ(r[0], 0.5f);     // down: leaves the world, no return -> range_max (Stage)
  EXPECT_NEAR(r[1], 0.45, 1e-6);   // ahead: x = 0.7
  EXPECT_NEAR(r[2], 0.45, 1e-6);   // left: y = 0.8
  EXPECT_NEAR(c.angleIncrement(), M_PI / 2, 1e-12);
  laser.scan(g, {0.66, 0.35, 0.0}, rng, r);  // laser at (0.71, 0.35): inside the wall
  EXPECT_FLOAT_EQ(r[1], 0.05f);    // clamped to range_min

  c.noise_sigma = 0.01;
  c.samples = 1;
  c.fov = 0.1;
  LaserModel noisy(c);
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    noisy.scan(g, {0.2, 0.35, 0.0}, rng, r);
    sum += r[0];
    sum2 += r[0] * r[0];
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.45, 0.001);
  EXPECT_NEAR(sd, 0.01, 0.001);
}

// The clearance skip must not change a single range: random rooms (walls, pillars and clutter of
// several densities), robots anywhere (inside walls, outside the grid too), every angle and range;
// equality of the doubles, not a tolerance.
TEST(RayCasting, ClearanceSkipGivesTheSameDistancesBitForBit) {
  std::mt19937 rng(11);
  long compared = 0, finite = 0, skipped_far = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const int w = 60 + 13 * trial, h = 50 + 7 * trial;
    const double res = trial % 2 ? 0.02 : 0.05;
    GridMap g(w, h, res, {-1.3 + 0.1 * trial, 0.7});
    std::uniform_int_distribution<int> X(0, w - 1), Y(0, h - 1), len(1, 40);
    const int walls = 2 + trial % 5, clutter = (trial % 3) * w * h / 200;
    for (int k = 0; k < walls; ++k) {  // long axis-parallel walls
      const int x = X(rng), y = Y(rng), n = len(rng) * 3;
      for (int j = 0; j < n; ++j) {
        if (k % 2 && x + j < w) g.cells()[g.index(x + j, y)] = 1;
        if (!(k % 2) && y + j < h) g.cells()[g.index(x, y + j)] = 1;
      }
    }
    for (int k = 0; k < clutter; ++k) g.cells()[g.index(X(rng), Y(rng))] = 1;
    const DiscCollisionChecker checker(g, 0.2);
    const float* clearance = checker.clearance().data();
    std::uniform_real_distribution<double> px(g.origin().x - 0.3, g.origin().x + w * res + 0.3),
        py(g.origin().y - 0.3, g.origin().y + h * res + 0.3), angle(-M_PI, M_PI), range(0.05, 12.0);
    for (int q = 0; q < 400; ++q) {
      double x = px(rng), y = py(rng);
      if (q % 7 == 0) x = g.origin().x + std::floor((x - g.origin().x) / res) * res;  // on a cell boundary
      const double a = q % 11 == 0 ? M_PI / 2 * (q % 4) : angle(rng);              // axis-parallel too
      const double r = range(rng);
      const double want = castRay(g, x, y, a, r), got = castRayWithClearance(g, x, y, a, r, clearance);
      if (std::isinf(want)) EXPECT_TRUE(std::isinf(got)) << trial << " " << q;
      else EXPECT_EQ(got, want) << "trial " << trial << " from (" << x << ", " << y << ") angle " << a;
      ++compared;
      finite += std::isfinite(want);
      skipped_far += std::isfinite(want) && want > 10 * res;
    }
  }
  EXPECT_EQ(compared, 24 * 400);
  EXPECT_GT(finite, 2000);
  EXPECT_GT(skipped_far, 1000);  // long beams, where the skip does its work
}

TEST(RayCasting, LaserScanWithClearanceEqualsThePlainScan) {
  const GridMap g = room();
  const DiscCollisionChecker checker(g, 0.2);
  LaserConfig c;
  c.samples = 181;
  c.range_max = 5.0;
  c.noise_sigma = 0.01;
  const LaserModel laser(c);
  std::mt19937_64 a(3), b(3);
  std::vector<float> plain, skipped;
  laser.scan(g, {0.25, 0.35, 0.3}, a, plain);
  laser.scan(g, {0.25, 0.35, 0.3}, b, skipped, checker.clearance().data());
  EXPECT_EQ(plain, skipped);
}
