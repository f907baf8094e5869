#include <gtest/gtest.h>

#include "ascii_grid.h"
#include "partial_map/visible_area_gain.h"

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
