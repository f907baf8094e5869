// map_server YAML + image: map_server's trinary classification and origin.
#include <gtest/gtest.h>

#include "stage_like_sim/world/map_server_loader.h"
#include "stage_like_sim/world/world_loader.h"
#include "stage_like_sim/world/world_rasterizer.h"
#include "test_helpers.h"

using namespace stage_like_sim;

static const std::string kFixtures = FIXTURE_DIR;

TEST(MapServerLoader, TrinaryClassificationAndOrigin) {
  const std::string dir = test_helpers::tempDir();
  // Top row: 0 (occupied), 100 (p = 0.61: unknown), 254 (free), 205 (p = 0.196: unknown).
  // Bottom row: all free.
  test_helpers::writePgm(dir, "m.pgm", 4, 2, {0, 100, 254, 205, 254, 254, 254, 254});
  const std::string yaml = test_helpers::writeFile(
      dir, "m.yaml", "image: m.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const WorldDescription w = loadMapServerWorld(yaml);
  ASSERT_EQ(w.bitmaps.size(), 1u);
  const GridMap g = rasterizeWorld(w, 0.5);
  // Bottom-left corner of the image at the origin (1, 2), y up.
  auto occ = [&](double x, double y) { return g.occupied(g.cellX(x), g.cellY(y)); };
  EXPECT_TRUE(occ(1.25, 2.75));   // 0: occupied
  EXPECT_TRUE(occ(1.75, 2.75));   // unknown: an obstacle for the simulator
  EXPECT_FALSE(occ(2.25, 2.75));  // free
  EXPECT_TRUE(occ(2.75, 2.75));   // p == free_thresh is not free (strict <)
  for (double x = 1.25; x < 3.0; x += 0.5) EXPECT_FALSE(occ(x, 2.25));
  EXPECT_EQ(g.occupiedCount(), 3u);
}

TEST(MapServerLoader, NegateInvertsTheImage) {
  const std::string dir = test_helpers::tempDir();
  test_helpers::writePgm(dir, "m.pgm", 2, 1, {0, 255});
  const std::string yaml =
      test_helpers::writeFile(dir, "m.yaml", "image: m.pgm\nresolution: 1.0\norigin: [0, 0, 0]\nnegate: 1\n");
  const GridMap g = rasterizeWorld(loadMapServerWorld(yaml), 1.0);
  EXPECT_FALSE(g.occupied(g.cellX(0.5), g.cellY(0.5)));
  EXPECT_TRUE(g.occupied(g.cellX(1.5), g.cellY(0.5)));
}

TEST(MapServerLoader, FixtureYamlMatchesTheStageWorld) {
  WorldLoadOptions o;
  o.start_pose = Pose2D{-5.0, 0.0, 0.0};
  const LoadedWorld y = loadWorld(kFixtures + "/rooms.yaml", o);
  const LoadedWorld s = loadWorld(kFixtures + "/simple.world", WorldLoadOptions{});
  EXPECT_EQ(y.grid.occupiedCount(), s.grid.occupiedCount());
  for (double x = -9.975; x < 10; x += 0.05)
    for (double yy = -5.975; yy < 6; yy += 0.05)
      ASSERT_EQ(y.grid.occupied(y.grid.cellX(x), y.grid.cellY(yy)), s.grid.occupied(s.grid.cellX(x), s.grid.cellY(yy)))
          << x << " " << yy;
}

static std::string errorOf(const std::string& yaml_text, bool with_pose = true) {
  const std::string dir = test_helpers::tempDir();
  test_helpers::writePgm(dir, "m.pgm", 2, 1, {0, 255});
  const std::string yaml = test_helpers::writeFile(dir, "m.yaml", yaml_text);
  WorldLoadOptions o;
  if (with_pose) o.start_pose = Pose2D{1.5, 0.5, 0.0};
  o.robot_radius = 0.2;
  try {
    loadWorld(yaml, o);
  } catch (const WorldError& e) {
    const std::string m = e.what();
    return m.substr(m.find("m.yaml"));
  }
  return "";
}

TEST(MapServerLoader, BadMapsAreRefused) {
  EXPECT_EQ(errorOf("resolution: 1.0\norigin: [0, 0, 0]\n"), "m.yaml:1: missing key 'image'");
  EXPECT_EQ(errorOf("image: m.pgm\norigin: [0, 0, 0]\n"), "m.yaml:1: missing key 'resolution'");
  EXPECT_EQ(errorOf("image: m.pgm\nresolution: 1.0\norigin: [0, 0]\n"), "m.yaml:3: 'origin' must be [x, y, yaw]");
  EXPECT_EQ(errorOf("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n"), "m.yaml:2: resolution must be positive");
  EXPECT_NE(errorOf("image: nothere.png\nresolution: 1.0\norigin: [0, 0, 0]\n").find("m.yaml:1: image '"),
            std::string::npos);
  EXPECT_EQ(errorOf("image: m.pgm\nresolution: 1.0\norigin: [0, 0, 0]\n", false),
            "m.yaml: a map_server YAML has no robot; give the start pose (~start_pose x,y,yaw)");
  EXPECT_NE(errorOf("image: m.pgm\nresolution: [1\n").find("m.yaml:"), std::string::npos);
}
