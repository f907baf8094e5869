// Features of Stage's example worlds, one test each, checked as a user would
// see them: the ground-truth grid, what the laser returns and where the robot
// stops. Every world stands in rooms.png (interior x in [-9.8, 9.8], y in
// [-5.8, 5.8], a wall at x = 0 with a door at y in [-0.5, 0.5], a wall at
// y in [2.8, 3.0] for x > 0.2), on a 5 cm grid whose cell edges are at
// multiples of 0.05 m, so faces placed on them give exact ranges.
#include <gtest/gtest.h>

#include <algorithm>

#include "stage_like_sim/world/disc_collision.h"
#include "stage_like_sim/world/stage_world_loader.h"
#include "stage_like_sim/world/world_loader.h"
#include "test_helpers.h"

using namespace stage_like_sim;

static const std::string kFixtures = FIXTURE_DIR;

static bool occupiedAt(const GridMap& g, double x, double y) { return g.occupied(g.cellX(x), g.cellY(y)); }

// A temporary folder holding rooms.png.
static std::string newDir() {
  const std::string dir = test_helpers::tempDir();
  std::system(("cp " + kFixtures + "/rooms.png " + dir + "/").c_str());
  return dir;
}

// rooms.png as a floorplan, then `body`. The first position model in `body` is the robot.
static std::string writeWorld(const std::string& body, const std::string& dir = newDir()) {
  return test_helpers::writeFile(dir, "f.world",
                                 "resolution 0.05\nmodel( name \"rooms\" bitmap \"rooms.png\" size [20 12 0.8] )\n" +
                                     body);
}

static LoadedWorld load(const std::string& body, const WorldLoadOptions& o = {}) {
  return loadWorld(writeWorld(body), o);
}

// The loader's message for a refused world, from the world file's name on.
static std::string errorOf(const std::string& body) {
  try {
    load(body);
  } catch (const WorldError& e) {
    const std::string msg = e.what();
    return msg.substr(msg.find("f.world"));
  }
  return "";
}

static bool hasWarning(const WorldDescription& w, const std::string& part) {
  return std::any_of(w.warnings.begin(), w.warnings.end(),
                     [&](const std::string& s) { return s.find(part) != std::string::npos; });
}

// A robot with a 181-beam, 180 degree laser: beam 90 looks straight ahead.
static const std::string kBot =
    "define bot position ( ranger( sensor( range [0 10] fov 180 samples 181 ) ) )\n";

static float ahead(const std::vector<float>& scan) { return scan[scan.size() / 2]; }

TEST(StageReturns, RangerVisibleModelsAreSolidOnlyModelsNothingSeesAreIgnored) {
  const LoadedWorld lw = load(kBot +
      "bot( name \"r\" pose [-5 0 0 0] )\n"
      // Stage's stock map.inc floorplan: seen by rangers, obstacle_return 0.
      "model( name \"stock\" pose [5 -2 0 0] size [1 1 1] obstacle_return 0 ranger_return 0.5 )\n"
      "model( name \"zero\" pose [5 -4 0 0] size [1 1 1] obstacle_return 0 ranger_return 0 )\n"
      "model( name \"zone\" pose [2 -2 0 0] size [1 1 1] obstacle_return 0 ranger_return -1 )\n"
      "model( name \"glass\" pose [2 -4 0 0] size [1 1 1] ranger_return -1 )\n"
      "model( name \"s3_dark\" pose [8 -2 0 0] size [1 1 1] obstacle_return 0 laser_return 0 )\n"
      "model( name \"s3_seen\" pose [8 -4 0 0] size [1 1 1] obstacle_return 0 laser_return 1 )\n");
  const GridMap& g = lw.grid;
  EXPECT_TRUE(occupiedAt(g, 5.0, -2.0));   // rangers see it: solid for our robot too
  EXPECT_TRUE(occupiedAt(g, 5.0, -4.0));   // ranger_return 0 is still seen (only < 0 is transparent)
  EXPECT_FALSE(occupiedAt(g, 2.0, -2.0));  // neither collides nor is seen: a zone
  EXPECT_TRUE(occupiedAt(g, 2.0, -4.0));   // collides; one grid, so the laser sees it as well
  EXPECT_FALSE(occupiedAt(g, 8.0, -2.0));  // Stage 3 laser_return 0 without ranger_return: transparent
  EXPECT_TRUE(occupiedAt(g, 8.0, -4.0));
  const WorldDescription& w = lw.description;
  EXPECT_TRUE(hasWarning(w, "'zone' is neither an obstacle nor seen by rangers (obstacle_return 0, ranger_return < 0); ignored"));
  EXPECT_TRUE(hasWarning(w, "'s3_dark' is neither an obstacle nor seen by rangers (obstacle_return 0, laser_return 0)"));
  EXPECT_TRUE(hasWarning(w, "'glass' is transparent to rangers but an obstacle"));
  EXPECT_FALSE(hasWarning(w, "'stock'"));
}

TEST(StageReturns, StockFloorplanWithObstacleReturnZeroStopsTheRobot) {
  // map.inc's floorplan as Stage ships it, and a wall of that kind 3.9 m ahead.
  const LoadedWorld lw = loadWorld(writeWorld(kBot +
      "define floorplan model ( boundary 1 gui_move 0 ranger_return 0.5 obstacle_return 0 )\n"
      "floorplan( name \"cave\" bitmap \"rooms.png\" size [20 12 0.8] )\n"
      "bot( name \"r\" pose [-5 0 0 0] )\n"
      "floorplan( name \"wall\" pose [-1 0 0 0] size [0.2 2 1] )\n"), {});
  EXPECT_TRUE(occupiedAt(lw.grid, -9.9, 0.0));  // the floorplan's outer wall
  Simulation sim = test_helpers::simulationOf(lw);
  EXPECT_NEAR(ahead(test_helpers::firstScan(sim)), 3.9, 1e-3);  // the wall's face at x = -1.1
  ASSERT_TRUE(test_helpers::driveUntilStall(sim, 0.5, 20.0));
  EXPECT_NEAR(sim.truePose().x, -1.1 - 0.2, 2e-3);
}

TEST(StageZone, ZoneIsIgnoredByTheLaserAndTheRobot) {
  // map.inc's zone (obstacle_return 0, ranger_return -1) around the start, a wall 3.9 m ahead.
  const LoadedWorld lw = load(kBot +
      "define zone model ( color \"orange\" size [4 4 0.01] obstacle_return 0 ranger_return -1 )\n"
      "bot( name \"r\" pose [-5 0 0 0] )\n"
      "zone( name \"z\" pose [-3.5 0 0 0] )\n"
      "model( name \"wall\" pose [-1 0 0 0] size [0.2 2 1] )\n");
  EXPECT_FALSE(occupiedAt(lw.grid, -3.5, 0.0));
  EXPECT_FALSE(occupiedAt(lw.grid, -1.52, 1.98));  // the zone's corner
  EXPECT_TRUE(hasWarning(lw.description, "'z' is neither an obstacle nor seen by rangers"));
  Simulation sim = test_helpers::simulationOf(lw);
  EXPECT_NEAR(ahead(test_helpers::firstScan(sim)), 3.9, 1e-3);  // through the zone to the wall
  ASSERT_TRUE(test_helpers::driveUntilStall(sim, 0.5, 20.0));
  EXPECT_NEAR(sim.truePose().x, -1.1 - 0.2, 2e-3);
}

TEST(StageBoundary, Boundary1FramesABitmapModel) {
  // Only the four corner pixels are dark: without a boundary the model is open.
  const std::string dir = newDir();
  std::vector<unsigned char> px(100 * 60, 255);
  px[0] = px[99] = px[59 * 100] = px[59 * 100 + 99] = 0;
  test_helpers::writePgm(dir, "corners.pgm", 100, 60, px);
  for (int boundary : {1, 0}) {
    const LoadedWorld lw = loadWorld(
        writeWorld(kBot + "bot( name \"r\" pose [5 -2 0 0] )\n"
                          "model( name \"pen\" bitmap \"corners.pgm\" size [4 2 1] pose [5 -2 0 0] boundary " +
                       std::to_string(boundary) + " )\n",
                   dir),
        {});
    const GridMap& g = lw.grid;
    Simulation sim = test_helpers::simulationOf(lw);
    const float range = ahead(test_helpers::firstScan(sim));
    ASSERT_TRUE(test_helpers::driveUntilStall(sim, 0.5, 30.0));
    if (boundary) {
      // A one-cell frame along the model's size: x in [3, 7], y in [-3, -1].
      for (const Point2D& p : {Point2D{3.02, -2}, Point2D{6.98, -2}, Point2D{5, -2.98}, Point2D{5, -1.02}})
        EXPECT_TRUE(occupiedAt(g, p.x, p.y)) << p.x << " " << p.y;
      EXPECT_FALSE(occupiedAt(g, 3.07, -2.0));
      EXPECT_FALSE(occupiedAt(g, 6.93, -2.0));
      EXPECT_FALSE(occupiedAt(g, 5.0, -1.07));
      EXPECT_NEAR(range, 1.95, 1e-3);
      EXPECT_NEAR(sim.truePose().x, 6.95 - 0.2, 2e-3);
    } else {
      EXPECT_FALSE(occupiedAt(g, 3.02, -2.0));
      EXPECT_FALSE(occupiedAt(g, 6.98, -2.0));
      EXPECT_TRUE(occupiedAt(g, 6.99, -1.01));  // a corner pixel
      EXPECT_NEAR(range, 9.8 - 5.0, 1e-3);     // out to the floorplan's east wall
      EXPECT_NEAR(sim.truePose().x, 9.8 - 0.2, 2e-3);
    }
  }
}

TEST(StageBoundary, Boundary1FramesTheBlocksWhenTheModelHasNoSize) {
  // The triangle's bounding box, 2 m x 1 m around (5, -4.5), is the body's extent.
  const LoadedWorld lw = load(kBot +
      "bot( name \"r\" pose [-5 0 0 0] )\n"
      "model( name \"tri\" pose [5 -4.5 0 0] boundary 1\n"
      "       block( points 3 point[0] [0 0] point[1] [2 0] point[2] [0 1] ) )\n");
  const GridMap& g = lw.grid;
  EXPECT_TRUE(occupiedAt(g, 4.5, -4.75));   // the triangle
  EXPECT_FALSE(occupiedAt(g, 5.5, -4.3));   // above its hypotenuse, inside the frame
  EXPECT_TRUE(occupiedAt(g, 5.5, -4.02));   // the frame's top side
  EXPECT_TRUE(occupiedAt(g, 5.98, -4.3));   // its right side
  EXPECT_FALSE(occupiedAt(g, 5.5, -3.97));
}

TEST(StageOrigin, OriginOffsetsTheBodyButNotThePoseOrTheChildren) {
  // Turned by 90 degrees, origin [1 0]: the 1 m x 0.5 m body is centred 1 m north of the pose.
  const LoadedWorld lw = load(kBot +
      "bot( name \"r\" pose [5 -3 0 90] )\n"
      "model( name \"o\" pose [5 -2 0 90] size [1 0.5 1] origin [1 0 0 0] )\n"
      "model( name \"parent\" pose [8 -4 0 0] size [0.5 0.5 1] origin [0 1 0 0]\n"
      "       model( name \"child\" pose [0 -1 0 0] size [0.5 0.5 1] ) )\n");
  const GridMap& g = lw.grid;
  EXPECT_TRUE(occupiedAt(g, 5.0, -1.0));
  EXPECT_TRUE(occupiedAt(g, 4.78, -1.0));
  EXPECT_TRUE(occupiedAt(g, 5.0, -0.52));
  EXPECT_FALSE(occupiedAt(g, 5.0, -2.0));  // the pose itself
  EXPECT_FALSE(occupiedAt(g, 5.3, -1.0));
  EXPECT_FALSE(occupiedAt(g, 5.0, -0.47));
  EXPECT_TRUE(occupiedAt(g, 8.0, -3.0));   // the parent's body, offset by its origin
  EXPECT_TRUE(occupiedAt(g, 8.0, -5.0));   // the child, posed from the parent's pose (as in Stage)
  EXPECT_FALSE(occupiedAt(g, 8.0, -4.0));
  // The robot (north-facing) sees the body's south face at y = -1.5 and stops 0.2 m before it.
  Simulation sim = test_helpers::simulationOf(lw);
  EXPECT_NEAR(ahead(test_helpers::firstScan(sim)), 1.5, 1e-3);
  ASSERT_TRUE(test_helpers::driveUntilStall(sim, 0.5, 20.0));
  EXPECT_NEAR(sim.truePose().y, -1.5 - 0.2, 2e-3);
}

TEST(StageBlocks, BlockPointsAreFilledPolygonsScaledToTheModelSize) {
  // An L in [0, 4]^2 scaled to 2 m x 2 m around (5, -2): (4,-3) (6,-3) (6,-2) (5,-2) (5,-1) (4,-1).
  const LoadedWorld lw = load(kBot +
      "bot( name \"r\" pose [2 -2.5 0 0] )\n"
      "model( name \"L\" pose [5 -2 0 0] size [2 2 1]\n"
      "       block( points 6 point[0] [0 0] point[1] [4 0] point[2] [4 2] point[3] [2 2]\n"
      "              point[4] [2 4] point[5] [0 4] z [0 1] ) )\n"
      // Two blocks share one bounding box [0, 4] x [0, 1], scaled to 2 m x 0.5 m around (5, -4.5).
      "model( name \"pair\" pose [5 -4.5 0 0] size [2 0.5 1]\n"
      "       block( points 4 point[0] [0 0] point[1] [1 0] point[2] [1 1] point[3] [0 1] )\n"
      "       block( points 4 point[0] [3 0] point[1] [4 0] point[2] [4 1] point[3] [3 1] ) )\n");
  const GridMap& g = lw.grid;
  EXPECT_TRUE(occupiedAt(g, 4.5, -2.5));
  EXPECT_TRUE(occupiedAt(g, 5.5, -2.5));
  EXPECT_TRUE(occupiedAt(g, 4.5, -1.5));
  EXPECT_TRUE(occupiedAt(g, 4.1, -1.1));   // filled, not just outlined
  EXPECT_FALSE(occupiedAt(g, 5.5, -1.5));  // the notch
  EXPECT_FALSE(occupiedAt(g, 6.1, -2.5));
  EXPECT_FALSE(occupiedAt(g, 3.9, -2.0));
  EXPECT_TRUE(occupiedAt(g, 4.25, -4.5));
  EXPECT_TRUE(occupiedAt(g, 5.75, -4.5));
  EXPECT_FALSE(occupiedAt(g, 5.0, -4.5));  // the gap between the two
  EXPECT_FALSE(occupiedAt(g, 6.1, -4.5));
  EXPECT_FALSE(occupiedAt(g, 5.0, -4.8));
  Simulation sim = test_helpers::simulationOf(lw);
  EXPECT_NEAR(ahead(test_helpers::firstScan(sim)), 2.0, 1e-3);
  ASSERT_TRUE(test_helpers::driveUntilStall(sim, 0.5, 20.0));
  EXPECT_NEAR(sim.truePose().x, 4.0 - 0.2, 2e-3);
}

TEST(StageBlocks, BadBlocksAreRefusedWithTheirLine) {
  const std::string bot = kBot + "bot( pose [-5 0 0 0] )\n";
  EXPECT_EQ(errorOf(bot + "model( size [1 1 1]\n block( points 2 point[0] [0 0] point[1] [1 0] ) )\n"),
            "f.world:6: a block needs 'points' >= 3");
  EXPECT_EQ(errorOf(bot + "model( size [1 1 1]\n block( points 3 point[0] [0 0]\n point[1] [1 0] ) )\n"),
            "f.world:6: block is missing point[2] [x y]");
  EXPECT_EQ(errorOf(bot + "model( size [1 1 1]\n block( points 3 point[0] [0 0] point[1] [1 0] point[2] [2 0] ) )\n"),
            "f.world:6: degenerate block polygon");
}

TEST(StageRobots, FirstPositionModelIsOursTheOthersAreStaticObstacles) {
  const std::string bots = kBot +
      "define pioneer bot ( size [0.44 0.38 0.22] origin [-0.04 0 0 0]\n"
      "  block( points 4 point[0] [-1 -1] point[1] [1 -1] point[2] [1 1] point[3] [-1 1] ) )\n"
      "pioneer( name \"a\" pose [-5 0 0 0] )\n"
      "pioneer( name \"b\" pose [-1.82 0 0 180] )\n"
      "pioneer( name \"c\" pose [-5 3 0 90] )\n";
  const LoadedWorld lw = load(bots);
  const WorldDescription& w = lw.description;
  EXPECT_EQ(w.robot.name, "a");
  EXPECT_EQ(w.robot.rangers.size(), 1u);  // only a's laser
  EXPECT_TRUE(hasWarning(w, "position model 'b' is not the simulated robot; it is a static obstacle"));
  EXPECT_TRUE(hasWarning(w, "position model 'c' is not the simulated robot; it is a static obstacle"));
  const GridMap& g = lw.grid;
  EXPECT_FALSE(occupiedAt(g, -5.0, 0.0));  // our robot is not in the grid
  // b, turned by 180 degrees, its body 0.04 m behind its pose: x in [-2.0, -1.56].
  EXPECT_TRUE(occupiedAt(g, -1.6, 0.0));
  EXPECT_FALSE(occupiedAt(g, -1.53, 0.0));
  EXPECT_FALSE(occupiedAt(g, -2.03, 0.0));
  // c, turned by 90 degrees: y in [2.74, 3.18].
  EXPECT_TRUE(occupiedAt(g, -5.0, 2.76));
  EXPECT_TRUE(occupiedAt(g, -5.0, 3.16));
  EXPECT_FALSE(occupiedAt(g, -5.0, 2.68));
  EXPECT_FALSE(occupiedAt(g, -5.0, 3.22));
  // a's laser sees b, and a stops at it.
  Simulation sim = test_helpers::simulationOf(lw);
  EXPECT_NEAR(ahead(test_helpers::firstScan(sim)), 3.0, 1e-3);
  ASSERT_TRUE(test_helpers::driveUntilStall(sim, 0.5, 20.0));
  EXPECT_NEAR(sim.truePose().x, -2.0 - 0.2, 2e-3);
  // ~robot_name picks another one; a becomes an obstacle in its place.
  WorldLoadOptions o;
  o.robot_name = "b";
  const LoadedWorld lb = load(bots, o);
  EXPECT_EQ(lb.description.robot.name, "b");
  EXPECT_FALSE(occupiedAt(lb.grid, -1.8, 0.0));
  EXPECT_TRUE(occupiedAt(lb.grid, -5.0, 0.0));
  EXPECT_TRUE(hasWarning(lb.description, "position model 'a' is not the simulated robot"));
}
