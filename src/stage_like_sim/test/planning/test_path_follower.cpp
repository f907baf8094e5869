// The local controller never drives the disc footprint into a known obstacle, even when the path
// it follows is stale and runs through obstacles the map has since gained.
#include <gtest/gtest.h>

#include <random>

#include "grid_fixtures.h"
#include "stage_like_sim/planning/astar_planner.h"
#include "stage_like_sim/planning/path_follower.h"
#include "unicycle_fixture.h"

using namespace stage_like_sim;  // shared geometry (Pose2D, Point2D, normalizeAngle)
using namespace stage_like_sim::planning;

namespace {
OccupancyGrid randomRoom(std::mt19937& rng, int blocks) {
  OccupancyGrid grid = fixtures::emptyGrid(60, 60);
  fixtures::addBorder(grid);
  std::uniform_int_distribution<int> pos(3, 52), size(1, 7);
  for (int i = 0; i < blocks; ++i) {
    const int x = pos(rng), y = pos(rng);
    fixtures::fillRect(grid, x, y, x + size(rng), y + size(rng));
  }
  return grid;
}

Point2D randomTraversable(const Costmap& cm, std::mt19937& rng) {
  std::uniform_int_distribution<int> c(1, 58);
  for (;;) {
    const int x = c(rng), y = c(rng);
    if (cm.costAt(x, y) == kFreeSpace) return cm.geometry.cellCenter(x, y);
  }
}
}  // namespace

TEST(PathFollower, NeverDrivesIntoAKnownObstacle) {
  std::mt19937 rng(2024);
  const FollowerParams params;
  int reached = 0, runs = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const bool stale = trial % 2 == 1;  // odd trials: the path ignores half of the obstacles
    const OccupancyGrid truth = randomRoom(rng, 10);
    OccupancyGrid planned_on = truth;
    if (stale) planned_on = randomRoom(rng, 0);
    const Costmap world = inflateOccupancyGrid(truth, InflationParams());
    const Costmap plan_map = inflateOccupancyGrid(planned_on, InflationParams());
    const Point2D start = randomTraversable(world, rng), goal = randomTraversable(world, rng);
    int sx, sy, gx, gy;
    plan_map.geometry.worldToCell(start.x, start.y, sx, sy);
    plan_map.geometry.worldToCell(goal.x, goal.y, gx, gy);
    AStarPlanner astar;
    const PlanResult plan = astar.plan(plan_map, sx, sy, gx, gy);
    if (!plan.found) continue;
    ++runs;
    PathFollower follower(params);
    follower.setPath(plan.points);
    fixtures::UnicycleRobot robot;
    robot.pose = {start.x, start.y, std::uniform_real_distribution<double>(-M_PI, M_PI)(rng)};
    for (int step = 0; step < 600; ++step) {
      const FollowerOutput out = follower.compute(robot.pose, world);
      ASSERT_LE(std::abs(out.cmd.v), params.max_vel_x + 1e-9);
      ASSERT_LE(std::abs(out.cmd.w), params.max_vel_theta + 1e-9);
      robot.apply(out.cmd, 0.1, world);
      ASSERT_GT(robot.min_clearance, params.robot_radius) << "trial " << trial << " step " << step;
      if (std::hypot(robot.pose.x - goal.x, robot.pose.y - goal.y) < 0.25) {
        if (!stale) ++reached;
        break;
      }
    }
  }
  EXPECT_GT(runs, 30);
  // With a valid path the follower also gets there.
  EXPECT_GE(reached, runs / 2 - 3);
}

TEST(PathFollower, StopsAndReportsBlockedInFrontOfAWall) {
  OccupancyGrid grid = fixtures::emptyGrid(50, 30);
  fixtures::fillRect(grid, 25, 0, 26, 29);  // a wall the path goes straight through
  const Costmap world = inflateOccupancyGrid(grid, InflationParams());
  PathFollower follower;
  std::vector<Point2D> path;
  for (int i = 0; i <= 40; ++i) path.push_back({0.5 + 0.1 * i, 1.5});
  follower.setPath(path);
  fixtures::UnicycleRobot robot;
  robot.pose = {0.5, 1.5, 0.0};
  bool blocked = false;
  for (int step = 0; step < 200; ++step) {
    const FollowerOutput out = follower.compute(robot.pose, world);
    blocked = blocked || out.blocked;
    robot.apply(out.cmd, 0.1, world);
    ASSERT_GT(robot.min_clearance, 0.2);
  }
  EXPECT_TRUE(blocked);
  EXPECT_LT(robot.pose.x, 2.5 - 0.2);
  EXPECT_GT(robot.pose.x, 1.5);  // it did drive up to the wall before stopping
}

TEST(PathFollower, BacksNoDeeperWhenAlreadyOverlapping) {
  // A map correction put the robot 0.1 m from a wall: it may only move away.
  OccupancyGrid grid = fixtures::emptyGrid(40, 40);
  fixtures::fillRect(grid, 0, 20, 39, 21);
  const Costmap world = inflateOccupancyGrid(grid, InflationParams());
  PathFollower follower;
  const Pose2D robot{2.0, 1.9, M_PI / 2};  // facing the wall at y = 2.0
  EXPECT_FALSE(follower.isSafe(robot, {0.3, 0.0}, 1.0, world));
  EXPECT_TRUE(follower.isSafe(robot, {0.0, 0.5}, 0.5, world));
  const Pose2D away{2.0, 1.9, -M_PI / 2};
  EXPECT_TRUE(follower.isSafe(away, {0.3, 0.0}, 1.0, world));
}

// Recorded in env07 (nearest, seed 0, lockstep, t = 1074 s): the map around the robot, origin moved to
// the window's corner. The robot's disc overlaps the top-left corner of a block by 1.7 cm, and the path
// leaves straight ahead of it (the carrot lies along the heading) before it turns over the block, so
// every forward arc starts towards the corner and the turn towards the carrot is zero. The robot stood
// there for the remaining 6100 s of the run; it must turn away from the corner and drive on.
TEST(PathFollower, TurnsAwayFromACornerItOverlapsWhenTheCarrotIsStraightAhead) {
  const OccupancyGrid grid = fixtures::gridFromAscii({
      "........................",
      "........................",
      "........................",
      "........................",
      "........................",
      "........................",
      "........................",
      "........................",
      "........................",
      "........................",
      "........................",
      "........................",
      "..............####......",
      "..............##?#......",
      "..............##?#......",
      "..............##?#......",
      "...............#?#......",
      "################?#......",
      "###############??#......",
      "?????????????????#......",
      "?????????????????#......",
      "?????????????????#......",
      "?????????????????#......",
      "?????????????????.......",
  });
  const Costmap world = inflateOccupancyGrid(grid, InflationParams());
  // The recorded plan, moved by the window's origin (-15.9, 1.3).
  std::vector<Point2D> path;
  for (const auto& p : std::vector<std::pair<double, double>>{
           {-14.65, 2.55}, {-14.75, 2.65}, {-14.85, 2.75}, {-14.75, 2.85}, {-14.65, 2.95}, {-14.55, 2.95},
           {-14.45, 2.95}, {-14.35, 2.95}, {-14.25, 2.95}, {-14.15, 2.95}, {-14.05, 2.95}, {-13.95, 2.95}})
    path.push_back({p.first + 15.9, p.second - 1.3});
  PathFollower follower;
  follower.setPath(path);
  fixtures::UnicycleRobot robot;
  robot.pose = {-14.682 + 15.9, 2.519 - 1.3, 1.274};
  const double start_clearance = segmentClearance(world, {robot.pose.x, robot.pose.y}, {robot.pose.x, robot.pose.y}, 0.4);
  ASSERT_LT(start_clearance, 0.2);  // the disc overlaps the block
  for (int step = 0; step < 300; ++step) {
    const FollowerOutput out = follower.compute(robot.pose, world);
    const double before = segmentClearance(world, {robot.pose.x, robot.pose.y}, {robot.pose.x, robot.pose.y}, 0.4);
    robot.apply(out.cmd, 0.1, world);
    const double after = segmentClearance(world, {robot.pose.x, robot.pose.y}, {robot.pose.x, robot.pose.y}, 0.4);
    ASSERT_GE(after, std::min(before, 0.2) - 1e-9) << "step " << step;  // never deeper into the block
  }
  // It got clear of the corner and went on along the path, over the block towards its far end.
  EXPECT_GT(segmentClearance(world, {robot.pose.x, robot.pose.y}, {robot.pose.x, robot.pose.y}, 0.4), 0.2);
  EXPECT_GT(robot.pose.x, -14.3 + 15.9);
}
