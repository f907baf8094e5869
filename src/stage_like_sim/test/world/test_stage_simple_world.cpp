// A world built like Stage's example worlds/simple.world (fixtures/stage_simple:
// stock-style map.inc whose floorplan has obstacle_return 0, pioneer.inc,
// sick.inc, resolution 0.02, a window, a 16 m cave, two Pioneers) loads, and
// its first robot drives and scans as it would in Stage. The cave's geometry
// is described in fixtures/stage_simple/generate_cave.py.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "stage_like_sim/world/disc_collision.h"
#include "stage_like_sim/world/laser_selection.h"
#include "stage_like_sim/world/world_loader.h"
#include "test_helpers.h"

using namespace stage_like_sim;

static const std::string kWorld = std::string(FIXTURE_DIR) + "/stage_simple/simple.world";

static bool occupiedAt(const GridMap& g, double x, double y) { return g.occupied(g.cellX(x), g.cellY(y)); }

static bool hasWarning(const WorldDescription& w, const std::string& part) {
  return std::any_of(w.warnings.begin(), w.warnings.end(),
                     [&](const std::string& s) { return s.find(part) != std::string::npos; });
}

// r0's start and the pillar on its heading (generate_cave.py).
static const Pose2D kStart{-6.946, -6.947, M_PI / 4};
static const Point2D kPillar{-3.0, -3.0};
static const double kPillarRadius = 0.8, kWall = 7.52;

// Distance along the ray from `p` at angle `a` to the pillar's circle (inf if it misses).
static double rayToPillar(const Pose2D& p, double a) {
  const double dx = p.x - kPillar.x, dy = p.y - kPillar.y;
  const double b = dx * std::cos(a) + dy * std::sin(a), c = dx * dx + dy * dy - kPillarRadius * kPillarRadius;
  const double disc = b * b - c;
  return disc < 0 ? INFINITY : -b - std::sqrt(disc);
}

TEST(StageSimpleWorld, LoadsWithTheCaveAsMapAndR0InFreeSpace) {
  const LoadedWorld lw = loadWorld(kWorld, WorldLoadOptions{});  // no longer "outside the map"
  const WorldDescription& w = lw.description;
  EXPECT_DOUBLE_EQ(w.resolution, 0.02);
  EXPECT_EQ(w.robot.name, "r0");
  EXPECT_NEAR(lw.start.x, kStart.x, 1e-12);
  EXPECT_NEAR(lw.start.y, kStart.y, 1e-12);
  EXPECT_NEAR(lw.start.yaw, kStart.yaw, 1e-12);
  EXPECT_TRUE(hasWarning(w, "'window' (GUI) is ignored"));
  EXPECT_TRUE(hasWarning(w, "position model 'r1' is not the simulated robot; it is a static obstacle"));
  EXPECT_TRUE(hasWarning(w, "controller 'wander' (ctrl) is not run"));
  // The floorplan (obstacle_return 0, ranger_return 0.5) is the map: 16 m x 16 m, about 31 % rock.
  const GridMap& g = lw.grid;
  EXPECT_DOUBLE_EQ(g.resolution(), 0.02);
  EXPECT_LE(g.origin().x, -8.0);
  EXPECT_GE(g.origin().x + g.width() * g.resolution(), 8.0);
  const double rock = g.occupiedCount() * 0.02 * 0.02 / (16.0 * 16.0);
  EXPECT_GT(rock, 0.28);
  EXPECT_LT(rock, 0.36);
  for (const Point2D& p : {Point2D{-7.9, 0}, Point2D{7.9, 0}, Point2D{0, 7.9}, Point2D{0, -7.9}})
    EXPECT_TRUE(occupiedAt(g, p.x, p.y)) << p.x << " " << p.y;
  // r0 stands in free space, 0.57 m from the straight west and south walls.
  EXPECT_FALSE(discOverlapsObstacle(g, kStart.x, kStart.y, 0.2));
  EXPECT_TRUE(occupiedAt(g, -kWall - 0.01, kStart.y));
  EXPECT_FALSE(occupiedAt(g, -kWall + 0.01, kStart.y));
  EXPECT_TRUE(occupiedAt(g, kStart.x, -kWall - 0.01));
  EXPECT_FALSE(occupiedAt(g, kStart.x, -kWall + 0.01));
  EXPECT_TRUE(occupiedAt(g, kPillar.x, kPillar.y));
  // r1 (turned by 180 degrees, origin -0.04 m) is an obstacle of the Pioneer's size.
  EXPECT_TRUE(occupiedAt(g, 4.5, 0.5));
  EXPECT_TRUE(occupiedAt(g, 4.74, 0.5));
  EXPECT_FALSE(occupiedAt(g, 4.80, 0.5));
  EXPECT_FALSE(occupiedAt(g, 4.26, 0.5));
}

TEST(StageSimpleWorld, TheSickLaserSeesTheWallsAndThePillarAtTheirRanges) {
  const LoadedWorld lw = loadWorld(kWorld, WorldLoadOptions{});
  // 16 sonars and the LMS200; /scan comes from the LMS200.
  ASSERT_EQ(lw.description.robot.rangers.size(), 17u);
  const RangerSpec* laser = selectLaser(lw.description.robot.rangers, "");
  ASSERT_NE(laser, nullptr);
  EXPECT_EQ(laser->name, "sicklaser");
  EXPECT_EQ(laser->samples, 180);
  EXPECT_NEAR(laser->fov, M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(laser->range_max, 8.0);
  Simulation sim = test_helpers::simulationOf(lw);
  const std::vector<float> scan = test_helpers::firstScan(sim);
  ASSERT_EQ(scan.size(), 180u);
  const LaserConfig& lc = sim.laser().config();
  // First beam at -45 degrees (world) to the south wall, last at 135 degrees to the west wall.
  EXPECT_NEAR(scan.front(), (kStart.y + kWall) / std::sin(M_PI / 4), 1e-3);
  EXPECT_NEAR(scan.back(), (kStart.x + kWall) / std::cos(M_PI / 4), 1e-3);
  // Beams within 4 degrees of the heading end on the pillar (a disc drawn in 3.2 cm pixels).
  int on_pillar = 0;
  for (int i = 0; i < lc.samples; ++i) {
    const double rel = lc.angleMin() + i * lc.angleIncrement();
    if (std::fabs(rel) > 4.0 * M_PI / 180.0) continue;
    const double expected = rayToPillar(kStart, kStart.yaw + rel);
    EXPECT_NEAR(scan[i], expected, 0.06) << "beam " << i;
    ++on_pillar;
  }
  EXPECT_GE(on_pillar, 8);
  EXPECT_NEAR(scan[89], rayToPillar(kStart, kStart.yaw + lc.angleMin() + 89 * lc.angleIncrement()), 0.04);
}

TEST(StageSimpleWorld, R0DrivesForwardAndStopsAtThePillar) {
  const LoadedWorld lw = loadWorld(kWorld, WorldLoadOptions{});
  Simulation sim = test_helpers::simulationOf(lw);
  EXPECT_DOUBLE_EQ(sim.config().limits.max_linear_speed, 0.5);  // pioneer.inc's velocity_bounds
  ASSERT_TRUE(test_helpers::driveUntilStall(sim, 0.5, 30.0));
  const Pose2D& p = sim.truePose();
  EXPECT_GT(std::hypot(p.x - kStart.x, p.y - kStart.y), 4.0);
  EXPECT_NEAR(p.yaw, kStart.yaw, 1e-9);
  // Still on its 45 degree line, stopped with its 0.2 m disc against the 0.8 m pillar.
  EXPECT_NEAR((p.x - kStart.x) - (p.y - kStart.y), 0.0, 1e-6);
  const double d = std::hypot(p.x - kPillar.x, p.y - kPillar.y);
  EXPECT_GT(d, kPillarRadius + 0.2 - 0.03);
  EXPECT_LT(d, kPillarRadius + 0.2 + 0.06);
  // It stays there: pushing on does not move it into the rock.
  EXPECT_TRUE(test_helpers::driveUntilStall(sim, 0.5, 2.0));
  EXPECT_NEAR(std::hypot(sim.truePose().x - p.x, sim.truePose().y - p.y), 0.0, 1e-9);
}

TEST(StageSimpleWorld, RobotNameR1MakesR0TheStaticObstacle) {
  WorldLoadOptions o;
  o.robot_name = "r1";
  const LoadedWorld lw = loadWorld(kWorld, o);
  EXPECT_EQ(lw.description.robot.name, "r1");
  EXPECT_NEAR(lw.start.x, 4.5, 1e-12);
  EXPECT_NEAR(lw.start.yaw, M_PI, 1e-12);
  EXPECT_FALSE(occupiedAt(lw.grid, 4.5, 0.5));
  EXPECT_TRUE(occupiedAt(lw.grid, kStart.x, kStart.y));
  EXPECT_TRUE(hasWarning(lw.description, "position model 'r0' is not the simulated robot"));
}
