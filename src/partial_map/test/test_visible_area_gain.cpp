#include <gtest/gtest.h>

#include "ascii_grid.h"
#include "partial_map/visible_area_gain.h"

#include <cmath>
#include <random>

using namespace partial_map;

VisibleAreaParams singleView(double range) {
  VisibleAreaParams p;
  p.range = range;
  p.num_samples = 1;
  return p;
}

TEST(VisibleAreaGain, EnclosedUnknownBlockIsCountedOnce) {
  const std::vector<std::string> rows = {
      "#########",
      "#...????#",
      "#...????#",
      "#########",
  };
  const GridMap g = asciiGrid(rows);
  VisibleAreaGain gain(singleView(10.0));
  EXPECT_NEAR(gain(g, at(rows, 3, 1)), 8 * 0.01, 1e-9);  // the 4x2 unknown cells
  // Evaluating again gives the same value (the per-evaluation marks are reset).
  EXPECT_NEAR(gain(g, at(rows, 3, 1)), 8 * 0.01, 1e-9);
}

TEST(VisibleAreaGain, WallsBlockRays) {
  const std::vector<std::string> rows = {
      "#########",
      "#...#???#",
      "#...#???#",
      "#########",
  };
  const GridMap g = asciiGrid(rows);
  VisibleAreaGain gain(singleView(10.0));
  EXPECT_DOUBLE_EQ(gain(g, at(rows, 2, 1)), 0.0);
}

TEST(VisibleAreaGain, RangeLimitsTheCount) {
  // A one-cell-high unknown corridor; from the centre of the candidate the cell boundaries along +x
  // are at 0.05, 0.15, ..., 0.45 m within a 0.5 m range: 5 cells.
  const std::vector<std::string> rows = {
      "##################",
      "#.???????????????#",
      "##################",
  };
  const GridMap g = asciiGrid(rows);
  VisibleAreaGain gain(singleView(0.5));
  EXPECT_NEAR(gain(g, at(rows, 1, 1)), 5 * 0.01, 1e-9);
  VisibleAreaGain far(singleView(10.0));
  EXPECT_NEAR(far(g, at(rows, 1, 1)), 15 * 0.01, 1e-9);  // all 15
}

TEST(VisibleAreaGain, SampledPositionsAddTheirViews) {
  // A room whose bottom wall has a 3-cell unknown gap.
  const std::vector<std::string> rows = {
      "###########",
      "#.........#",
      "#.........#",
      "#.........#",
      "#.........#",
      "###???#####",
  };
  const GridMap g = asciiGrid(rows);
  VisibleAreaParams p = singleView(10.0);
  const Cell candidate = at(rows, 8, 1);
  VisibleAreaGain one(p);
  const double alone = one(g, candidate);
  EXPECT_NEAR(alone, 3 * 0.01, 1e-9);  // the three unknown cells of the bottom row are in sight
  p.num_samples = 5;
  p.sample_radius = 0.2;
  const auto samples = sampleViewPositions(g, candidate, p);
  // Candidate (top-right of the room), then -x and -y; +x and +y fall on walls and are dropped.
  EXPECT_EQ(samples.size(), 3u);
  EXPECT_EQ(samples[0], candidate);
  // One cell around a cell in the middle of the room, all 5 positions are free.
  VisibleAreaParams tight = p;
  tight.sample_radius = 0.1;
  EXPECT_EQ(sampleViewPositions(g, at(rows, 5, 2), tight).size(), 5u);
  // The union of views counts each unknown cell once.
  VisibleAreaGain many(p);
  EXPECT_NEAR(many(g, candidate), 3 * 0.01, 1e-9);
}

namespace {

// The gain as computed before the ray tables (one traversal per ray with its own sine and cosine,
// every ray cast): the reference the table-driven count must equal.
double referenceGain(const GridMap& grid, const Cell& candidate, const VisibleAreaParams& p) {
  const double res = grid.resolution();
  const int rays = p.num_rays > 0 ? p.num_rays : std::max(8, static_cast<int>(std::ceil(2.0 * M_PI * p.range / res)));
  std::vector<uint8_t> seen(grid.size(), 0);
  int count = 0;
  for (const Cell& s : sampleViewPositions(grid, candidate, p))
    for (int k = 0; k < rays; ++k)
      VisibleAreaGain::traverse(res, p.range, s, 2.0 * M_PI * (k + 0.5) / rays, [&](int x, int y) {
        if (!grid.inBounds(x, y) || grid.isOccupied(x, y)) return false;
        if (grid.isUnknown(x, y) && !seen[grid.index(x, y)]) {
          seen[grid.index(x, y)] = 1;
          ++count;
        }
        return true;
      });
  return count * res * res;
}

// Random rooms: free space with walls and unknown blobs, the border cells unknown or free.
GridMap randomGrid(std::mt19937& rng, int w, int h, double res) {
  std::vector<int8_t> data(static_cast<std::size_t>(w) * h, 0);
  std::uniform_int_distribution<int> cell(0, 99);
  for (auto& v : data) {
    const int r = cell(rng);
    v = r < 12 ? 100 : (r < 40 ? -1 : (r < 45 ? 30 : 0));
  }
  return GridMap(w, h, res, -1.0, 2.0, data);
}

}  // namespace

TEST(VisibleAreaGain, RayTablesGiveTheReferenceCountOnRandomGrids) {
  std::mt19937 rng(7);
  int compared = 0, nonzero = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const double res = trial % 3 == 0 ? 0.05 : 0.1;
    const GridMap g = randomGrid(rng, 20 + trial * 3, 15 + trial * 2, res);
    VisibleAreaParams p;
    p.range = 0.5 + 0.35 * trial;
    p.num_samples = trial % 2 ? 5 : 1;
    p.sample_radius = 0.3;
    p.num_rays = trial % 4 == 1 ? 97 : 0;
    VisibleAreaGain gain(p);
    std::uniform_int_distribution<int> x(0, g.width() - 1), y(0, g.height() - 1);
    for (int q = 0; q < 20; ++q) {
      const Cell c{x(rng), y(rng)};
      if (!g.isFree(c)) continue;
      const double want = referenceGain(g, c, p);
      EXPECT_EQ(gain(g, c), want) << "trial " << trial << " cell " << c.x << "," << c.y;
      ++compared;
      nonzero += want > 0;
      // Stopping at a threshold: below it the exact area, at or above it some area >= the threshold.
      const double enough = 0.5 * want + res * res;
      const double got = gain(g, c, enough);
      if (want < enough) EXPECT_EQ(got, want);
      else EXPECT_GE(got, enough);
      EXPECT_LE(got, want);
    }
  }
  EXPECT_GT(compared, 200);
  EXPECT_GT(nonzero, 100);
}
