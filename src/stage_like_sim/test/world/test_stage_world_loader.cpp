// Stage worlds as Stage reads them: stage_ros-style includes and nested
// defines, a rotated floorplan, Stage 3 syntax, the laser choice, bad worlds.
#include <gtest/gtest.h>

#include <algorithm>

#include "stage_like_sim/world/bitmap_image.h"
#include "stage_like_sim/world/stage_world_loader.h"
#include "stage_like_sim/world/world_loader.h"
#include "test_helpers.h"

using namespace stage_like_sim;

static const std::string kFixtures = FIXTURE_DIR;

static bool occupiedAt(const GridMap& g, double x, double y) { return g.occupied(g.cellX(x), g.cellY(y)); }

TEST(StageWorldLoader, StageRosStyleWorldWithIncludesAndNestedDefines) {
  const WorldDescription w = loadStageWorld(kFixtures + "/simple.world");
  EXPECT_DOUBLE_EQ(w.resolution, 0.05);
  EXPECT_DOUBLE_EQ(w.interval_sim, 0.1);
  ASSERT_TRUE(w.has_robot);
  EXPECT_EQ(w.robot.name, "r0");
  EXPECT_DOUBLE_EQ(w.robot.pose.x, -5.0);
  EXPECT_DOUBLE_EQ(w.robot.pose.y, 0.0);
  // pioneer_base -> pioneer2dx_base_no_sonar -> pioneer2dx_base -> pioneer2dx
  EXPECT_DOUBLE_EQ(w.robot.max_linear_speed, 0.5);
  EXPECT_NEAR(w.robot.max_angular_speed, M_PI / 2, 1e-12);
  EXPECT_TRUE(w.robot.odom_error.empty());  // localization "gps" in pioneer.inc
  // 16 sonars from pioneer.inc plus the 541-beam lidar of the world file.
  ASSERT_EQ(w.robot.rangers.size(), 17u);
  const auto best = std::max_element(w.robot.rangers.begin(), w.robot.rangers.end(),
                                     [](const RangerSpec& a, const RangerSpec& b) { return a.samples < b.samples; });
  EXPECT_EQ(best->name, "lidar");
  EXPECT_EQ(best->samples, 541);
  EXPECT_DOUBLE_EQ(best->range_max, 10.0);
  EXPECT_NEAR(best->fov, 270.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(best->pose.x, 0.1, 1e-12);
  const RangerSpec& sonar0 = w.robot.rangers[0];
  EXPECT_EQ(sonar0.samples, 1);
  EXPECT_DOUBLE_EQ(sonar0.range_max, 5.0);
  EXPECT_NEAR(sonar0.pose.yaw, M_PI / 2, 1e-12);
  EXPECT_NEAR(sonar0.pose.x, 0.075, 1e-12);
  ASSERT_EQ(w.bitmaps.size(), 1u);
  EXPECT_TRUE(std::any_of(w.warnings.begin(), w.warnings.end(),
                          [](const std::string& s) { return s.find("'window' (GUI) is ignored") != std::string::npos; }));
}

TEST(StageWorldLoader, SimpleWorldGridMatchesTheBitmapPixelForPixel) {
  WorldLoadOptions o;
  const LoadedWorld lw = loadWorld(kFixtures + "/simple.world", o);
  const BitmapImage img = loadBitmap(kFixtures + "/rooms.png");
  size_t dark = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) dark += img.channel(x, y, 0) <= 127;
  // Pixel size == resolution and the grid is aligned to the pixels: a 1:1 copy
  // (the floorplan's boundary lies on the outer wall and adds nothing).
  EXPECT_EQ(lw.grid.occupiedCount(), dark);
  EXPECT_TRUE(occupiedAt(lw.grid, -9.9, 0.0));
  EXPECT_FALSE(occupiedAt(lw.grid, -9.7, 0.0));
  EXPECT_TRUE(occupiedAt(lw.grid, 0.0, 2.0));
  EXPECT_FALSE(occupiedAt(lw.grid, 0.0, 0.0));  // the door
  EXPECT_TRUE(occupiedAt(lw.grid, 5.0, 2.9));
  EXPECT_FALSE(occupiedAt(lw.grid, 5.0, 3.05));
  EXPECT_FALSE(occupiedAt(lw.grid, 0.25, 0.0));
  EXPECT_TRUE(occupiedAt(lw.grid, 0.15, 0.6));
}

TEST(StageWorldLoader, RotatedFloorplanBlockModelAndHokuyoLikeRanger) {
  WorldLoadOptions o;
  const LoadedWorld lw = loadWorld(kFixtures + "/willow.world", o);
  const auto& g = lw.grid;
  EXPECT_DOUBLE_EQ(g.resolution(), 0.02);
  // Floorplan at (1, 2) turned by 90 deg: local (lx, ly) -> world (1 - ly, 2 + lx).
  EXPECT_TRUE(occupiedAt(g, 1.0 - 3.0, 2.0));   // local (0, 3): the dividing wall
  EXPECT_FALSE(occupiedAt(g, 1.0, 2.0));        // local (0, 0): the door
  EXPECT_TRUE(occupiedAt(g, 1.0 - 2.9, 2.0 + 5.0));  // local (5, 2.9): the short wall
  EXPECT_TRUE(occupiedAt(g, 1.0 + 5.9, 2.0));   // local (0, -5.9): outer wall
  EXPECT_FALSE(occupiedAt(g, 1.0 + 5.7, 2.0 + 3.0));
  // The free-standing block: 0.5 m square at (4, 7).
  EXPECT_TRUE(occupiedAt(g, 4.0, 7.0));
  EXPECT_TRUE(occupiedAt(g, 4.24, 7.24));
  EXPECT_FALSE(occupiedAt(g, 4.27, 7.0));
  const auto& r = lw.description.robot;
  EXPECT_EQ(r.name, "era");
  EXPECT_NEAR(lw.start.yaw, M_PI / 2, 1e-12);
  ASSERT_EQ(r.rangers.size(), 1u);
  EXPECT_EQ(r.rangers[0].name, "topurg");
  EXPECT_EQ(r.rangers[0].samples, 1081);
  EXPECT_DOUBLE_EQ(r.rangers[0].range_max, 30.0);
  EXPECT_NEAR(r.rangers[0].pose.x, 0.05, 1e-12);
}

TEST(StageWorldLoader, Stage3SyntaxWithLaserModel) {
  const WorldDescription w = loadStageWorld(kFixtures + "/stage3.world");
  ASSERT_TRUE(w.has_robot);
  EXPECT_NEAR(w.robot.pose.yaw, M_PI / 4, 1e-12);
  ASSERT_EQ(w.robot.rangers.size(), 1u);
  EXPECT_EQ(w.robot.rangers[0].samples, 361);
  EXPECT_DOUBLE_EQ(w.robot.rangers[0].range_max, 6.0);
  EXPECT_NEAR(w.robot.rangers[0].fov, M_PI, 1e-12);
  EXPECT_NEAR(w.robot.rangers[0].pose.x, 0.05, 1e-12);
  // The indexed-block triangle (0,0) (1,0) (0,1) scaled to 1 m x 1 m around (5, -3).
  const GridMap g = loadWorld(kFixtures + "/stage3.world", WorldLoadOptions{}).grid;
  EXPECT_TRUE(occupiedAt(g, 4.6, -3.4));
  EXPECT_TRUE(occupiedAt(g, 4.6, -2.6));
  EXPECT_FALSE(occupiedAt(g, 5.4, -2.6));  // beyond the hypotenuse
  EXPECT_FALSE(occupiedAt(g, 5.6, -3.4));
}

static std::string loadError(const std::string& world_text, const std::string& name = "bad.world") {
  const std::string dir = test_helpers::tempDir();
  std::system(("cp " + kFixtures + "/rooms.png " + dir + "/").c_str());
  const std::string path = test_helpers::writeFile(dir, name, world_text);
  try {
    loadWorld(path, WorldLoadOptions{});
  } catch (const WorldError& e) {
    const std::string msg = e.what();
    return msg.substr(msg.find(name));  // drop the temporary directory
  }
  return "";
}

static const std::string kRobot = "position( name \"r\" pose [ -5 0 0 0 ] )\n";

TEST(StageWorldLoader, BadWorldsAreRefusedWithFileLineAndProblem) {
  const std::string missing = loadError("resolution 0.05\nmodel( bitmap \"missing.png\"\n size [20 12 1] )\n" + kRobot);
  EXPECT_EQ(missing.substr(0, 21), "bad.world:2: bitmap '");
  EXPECT_NE(missing.find("missing.png': cannot load bitmap"), std::string::npos) << missing;
  EXPECT_EQ(loadError("model( bitmap \"rooms.png\"\n size [20 0 1] )\n" + kRobot), "bad.world:2: zero or negative size");
  EXPECT_EQ(loadError("model( bitmap \"rooms.png\" size [20 12 1] )\nposition( pose [ 0 2 0 0 ] )\n").substr(0, 40),
            "bad.world:2: robot pose (0.000000, 2.000");
  EXPECT_NE(loadError("model( bitmap \"rooms.png\" size [20 12 1] )\nposition( pose [ 0 2 0 0 ] )\n")
                .find("is inside an obstacle"),
            std::string::npos);
  EXPECT_NE(loadError("model( bitmap \"rooms.png\" size [20 12 1] )\n\nposition( pose [ 50 0 0 0 ] )\n")
                .find("bad.world:3: robot pose (50.000000, 0.000000) is outside the map"),
            std::string::npos);
  EXPECT_EQ(loadError("model( bitmap \"rooms.png\" size [20 12 1] )\n"), "bad.world: no robot: the world has no position model");
  EXPECT_EQ(loadError("model( bitmap \"rooms.png\" size [20 12 1] )\nfoo( )\n" + kRobot),
            "bad.world:2: unknown model type or macro 'foo'");
  EXPECT_EQ(loadError("model( bitmap \"rooms.png\" size [20 12 1] pose [1 2 3 4 5] )\n" + kRobot),
            "bad.world:1: pose must be [x y z a] (Stage 4) or [x y a] (Stage 3)");
  EXPECT_EQ(loadError("resolution 0\nmodel( bitmap \"rooms.png\" size [20 12 1] )\n" + kRobot),
            "bad.world:1: resolution must be positive");
}

TEST(StageWorldLoader, RobotNameSelectsAmongPositionModels) {
  const std::string dir = test_helpers::tempDir();
  std::system(("cp " + kFixtures + "/rooms.png " + dir + "/").c_str());
  const std::string path = test_helpers::writeFile(
      dir, "two.world",
      "model( bitmap \"rooms.png\" size [20 12 1] )\nposition( name \"a\" pose [-5 0 0 0] size [0.4 0.4 0.2] )\n"
      "position( name \"b\" pose [5 0 0 0] )\n");
  StageLoadOptions so;
  so.robot_name = "b";
  const WorldDescription w = loadStageWorld(path, so);
  EXPECT_EQ(w.robot.name, "b");
  // The other position model stays in the world as a static obstacle.
  ASSERT_EQ(w.polygons.size(), 1u);
  EXPECT_NEAR(w.polygons[0].points[0].x, -5.2, 1e-12);
}

TEST(StageWorldLoader, ObstacleReturnZeroModelsAreNotObstacles) {
  const std::string dir = test_helpers::tempDir();
  std::system(("cp " + kFixtures + "/rooms.png " + dir + "/").c_str());
  std::system(("mkdir -p " + dir + "/include && cp " + kFixtures + "/include/map.inc " + dir + "/include/").c_str());
  const std::string path = test_helpers::writeFile(
      dir, "zone.world",
      "include \"include/map.inc\"\nfloorplan( bitmap \"rooms.png\" size [20 12 1] )\nzone( pose [-5 3 0 0] )\n"
      "model( pose [5 -3 0 0] size [1 1 1] )\nposition( pose [-5 0 0 0] )\n");
  const LoadedWorld lw = loadWorld(path, WorldLoadOptions{});
  EXPECT_FALSE(occupiedAt(lw.grid, -5.0, 3.0));
  EXPECT_TRUE(occupiedAt(lw.grid, 5.0, -3.0));
}
