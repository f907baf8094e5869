// Stage's bitmap rules: threshold 127 on the first channel, rows y-inverted,
// the dark pixels' bounding box scaled to the model size and centred on its pose.
#include <gtest/gtest.h>

#include "stage_like_sim/world/bitmap_image.h"
#include "stage_like_sim/world/stage_world_loader.h"
#include "stage_like_sim/world/world_rasterizer.h"
#include "test_helpers.h"

using namespace stage_like_sim;

static const std::string kFixtures = FIXTURE_DIR;

static GridMap loadModel(const std::string& bitmap, const std::string& props, double res) {
  const std::string dir = test_helpers::tempDir();
  std::system(("cp " + bitmap + " " + dir + "/").c_str());
  const std::string name = bitmap.substr(bitmap.find_last_of('/') + 1);
  const std::string path = test_helpers::writeFile(
      dir, "w.world", "model( bitmap \"" + name + "\" " + props + " )\nposition( pose [ 0 0 0 0 ] )\n");
  return rasterizeWorld(loadStageWorld(path), res);
}

TEST(BitmapScaling, ThresholdIsStagesFirstChannelAt127) {
  const std::string dir = test_helpers::tempDir();
  // One row: 127 (dark), 128 (light), 0, 255.
  test_helpers::writePgm(dir, "t.pgm", 4, 1, {127, 128, 0, 255});
  const auto img = loadBitmap(dir + "/t.pgm");
  const auto mask = stageObstacleMask(img);
  EXPECT_EQ(mask, (std::vector<uint8_t>{1, 0, 1, 0}));
  // Colour: only the first (red) channel counts, as in Stage's pb_pixel_is_set.
  std::string ppm = "P6\n2 1\n255\n";
  ppm += std::string("\xc8\x00\x00", 3);  // bright red, dark in luminance: free
  ppm += std::string("\x00\xff\xff", 3);  // cyan, bright in luminance: obstacle
  test_helpers::writeFile(dir, "c.ppm", ppm);
  EXPECT_EQ(stageObstacleMask(loadBitmap(dir + "/c.ppm")), (std::vector<uint8_t>{0, 1}));
}

TEST(BitmapScaling, RowsAreYInvertedAndBoundingBoxComputedBottomUp) {
  const std::string dir = test_helpers::tempDir();
  // 3 x 2 image, dark pixel in the TOP row, middle column.
  test_helpers::writePgm(dir, "t.pgm", 3, 2, {255, 0, 255, 255, 255, 255});
  const auto mask = stageObstacleMask(loadBitmap(dir + "/t.pgm"));
  EXPECT_EQ(mask, (std::vector<uint8_t>{0, 0, 0, 0, 1, 0}));  // row 0 = bottom
  const PixelBox b = obstacleBoundingBox(mask, 3, 2);
  EXPECT_EQ(b.min_x, 1);
  EXPECT_EQ(b.max_x, 2);
  EXPECT_EQ(b.min_y, 1);
  EXPECT_EQ(b.max_y, 2);
}

TEST(BitmapScaling, DarkPixelsBoundingBoxFillsTheModelSize) {
  // margin.png: a 10 x 10 px dark square inside a 40 x 30 px white image.
  const GridMap g = loadModel(kFixtures + "/margin.png", "size [5 5 1] pose [1 1 0 0]", 0.05);
  // The square, not the image, is stretched to 5 m x 5 m centred on (1, 1).
  EXPECT_EQ(g.occupiedCount(), 100u * 100u);
  EXPECT_TRUE(g.occupied(g.cellX(-1.49), g.cellY(-1.49)));
  EXPECT_TRUE(g.occupied(g.cellX(3.49), g.cellY(3.49)));
  EXPECT_FALSE(g.blocked(g.cellX(-1.51), g.cellY(1.0)));
  EXPECT_FALSE(g.blocked(g.cellX(1.0), g.cellY(3.51)));
}

TEST(BitmapScaling, AnisotropicSizeScalesAxesIndependently) {
  const GridMap g = loadModel(kFixtures + "/margin.png", "size [4 2 1]", 0.05);
  EXPECT_EQ(g.occupiedCount(), 80u * 40u);
  EXPECT_TRUE(g.occupied(g.cellX(1.99), g.cellY(0.99)));
  EXPECT_FALSE(g.blocked(g.cellX(2.01), g.cellY(0.0)));
  EXPECT_FALSE(g.blocked(g.cellX(0.0), g.cellY(1.01)));
}

TEST(BitmapScaling, RotatedModelKeepsItsAreaAndOrientation) {
  // 5 m x 1 m bar turned by 30 degrees.
  const GridMap g = loadModel(kFixtures + "/margin.png", "size [5 1 1] pose [0 0 0 30]", 0.05);
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  EXPECT_TRUE(g.occupied(g.cellX(2.4 * c), g.cellY(2.4 * s)));     // along the bar's axis
  EXPECT_FALSE(g.blocked(g.cellX(-0.7 * s), g.cellY(0.7 * c)));   // beyond its half width
  // Conservative coverage: every cell the bar overlaps, i.e. 2000 cells plus at most its rim.
  const double cells = 5.0 * 1.0 / (0.05 * 0.05), rim = 2 * (5.0 + 1.0) / 0.05 * 1.5;
  EXPECT_GE(g.occupiedCount(), static_cast<size_t>(cells));
  EXPECT_LE(g.occupiedCount(), static_cast<size_t>(cells + rim));
}

TEST(BitmapScaling, CoarserGridNeverLosesAThinWall) {
  // A 1-pixel (2 cm) wall on a 10 cm grid still blocks every row it crosses.
  const std::string dir = test_helpers::tempDir();
  std::vector<unsigned char> px(50 * 50, 255);
  for (int y = 0; y < 50; ++y) px[y * 50 + 23] = 0;
  for (int x = 0; x < 50; ++x) px[x] = 0;  // top row, so the bounding box is the whole width
  test_helpers::writePgm(dir, "thin.pgm", 50, 50, px);
  const GridMap g = loadModel(dir + "/thin.pgm", "size [1.0 1.0 1]", 0.1);
  for (double y = -0.45; y < 0.45; y += 0.1) {
    bool blocked = false;
    for (int ix = 0; ix < g.width(); ++ix)
      if (g.cellCenter(ix, 0).x > -0.1 && g.cellCenter(ix, 0).x < 0.1) blocked |= g.occupied(ix, g.cellY(y));
    EXPECT_TRUE(blocked) << "gap at y = " << y;
  }
}
