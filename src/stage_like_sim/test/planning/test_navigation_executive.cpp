// The goal state machine in closed loop with a perfect robot: SUCCEEDED across rooms, ABORTED with
// a reason for a goal in a wall, a goal that becomes a wall, an unreachable goal and no progress;
// replanning when the map update blocks the path.
#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include "grid_fixtures.h"
#include "stage_like_sim/planning/navigation_executive.h"
#include "unicycle_fixture.h"

using namespace stage_like_sim;  // shared geometry (Pose2D, Point2D, normalizeAngle)
using namespace stage_like_sim::planning;

namespace {
// Two 4 x 3 m rooms side by side, joined by a 0.8 m door in the wall at x = 4 m.
OccupancyGrid twoRooms() {
  OccupancyGrid grid = fixtures::emptyGrid(81, 31);
  fixtures::addBorder(grid);
  fixtures::fillRect(grid, 40, 0, 40, 30);
  fixtures::fillRect(grid, 40, 11, 40, 18, 0);
  return grid;
}

std::shared_ptr<const Costmap> costmapOf(const OccupancyGrid& g) {
  return std::make_shared<const Costmap>(inflateOccupancyGrid(g, InflationParams()));
}

struct DriveResult {
  GoalState state = GoalState::kActive;
  std::string reason;
  double time = 0.0;
  int replans = 0;
  std::vector<std::string> replan_reasons;
};

// Steps the executive at 10 Hz; `world` is what the robot collides with, `on_step` may change the map.
DriveResult drive(NavigationExecutive& ex, fixtures::UnicycleRobot& robot, const Costmap& world, double max_time,
          const std::function<void(int)>& on_step = nullptr, bool robot_moves = true) {
  DriveResult run;
  for (int step = 0; run.time < max_time; ++step) {
    if (on_step) on_step(step);
    const ExecutiveOutput out = ex.step(robot.pose, run.time);
    if (out.path_changed) {
      ++run.replans;
      run.replan_reasons.push_back(out.reason);
    }
    run.state = out.state;
    run.reason = out.reason;
    if (out.state != GoalState::kActive) break;
    if (robot_moves) robot.apply(out.cmd, 0.1, world);
    run.time += 0.1;
  }
  return run;
}
}  // namespace

TEST(NavigationExecutive, ReachesAGoalInTheNextRoom) {
  const OccupancyGrid grid = twoRooms();
  NavigationExecutive ex;
  ex.setCostmap(costmapOf(grid));
  fixtures::UnicycleRobot robot;
  robot.pose = {1.0, 1.0, M_PI};
  ex.setGoal({7.0, 2.2, M_PI / 2}, true, 0.0);
  const DriveResult run = drive(ex, robot, *ex.costmap(), 120.0);
  EXPECT_EQ(run.state, GoalState::kSucceeded) << run.reason;
  EXPECT_LE(std::hypot(robot.pose.x - 7.0, robot.pose.y - 2.2), ex.params().xy_goal_tolerance);
  EXPECT_LE(std::abs(normalizeAngle(robot.pose.yaw - M_PI / 2)), ex.params().yaw_goal_tolerance);
  EXPECT_GT(robot.min_clearance, 0.2);
  EXPECT_LT(run.time, 60.0);
  EXPECT_EQ(run.replans, 1);  // the map never changed: one plan is enough
}

TEST(NavigationExecutive, ReplansAsTheMapGrows) {
  // The robot first knows only a long detour; a map update reveals the direct door.
  OccupancyGrid truth = twoRooms();
  OccupancyGrid first = truth;
  fixtures::fillRect(first, 40, 11, 40, 18);      // door not seen as open yet: wall
  fixtures::fillRect(first, 40, 24, 40, 28, -1);  // an unknown gap at the top
  fixtures::fillRect(truth, 40, 24, 40, 28, -1);
  NavigationExecutive ex;
  ex.setCostmap(costmapOf(first));
  const Costmap world = inflateOccupancyGrid(truth, InflationParams());
  fixtures::UnicycleRobot robot;
  robot.pose = {1.0, 1.5, 0.0};
  ex.setGoal({7.0, 1.5, 0.0}, false, 0.0);
  double top_y_before = 0.0;
  const DriveResult run = drive(ex, robot, world, 120.0, [&](int step) {
    if (step == 1) for (const Point2D& p : ex.path()) top_y_before = std::max(top_y_before, p.y);
    if (step == 20) ex.setCostmap(costmapOf(truth));
  });
  EXPECT_EQ(run.state, GoalState::kSucceeded) << run.reason;
  EXPECT_GT(top_y_before, 2.3);  // the first plan went through the top gap
  ASSERT_GE(run.replans, 2);
  EXPECT_EQ(run.replan_reasons[1], "map updated");
  EXPECT_LT(run.time, 40.0);
}

TEST(NavigationExecutive, GoalInsideAWallIsAbortedWithAReason) {
  NavigationExecutive ex;
  ex.setCostmap(costmapOf(twoRooms()));
  fixtures::UnicycleRobot robot;
  robot.pose = {1.0, 1.0, 0.0};
  ex.setGoal({4.05, 0.5, 0.0}, false, 0.0);
  const DriveResult run = drive(ex, robot, *ex.costmap(), 10.0);
  EXPECT_EQ(run.state, GoalState::kAborted);
  EXPECT_NE(run.reason.find("inside a known obstacle"), std::string::npos) << run.reason;
  EXPECT_LT(run.time, 0.5);
}

TEST(NavigationExecutive, FrontierThatBecomesAWallIsAborted) {
  OccupancyGrid known = twoRooms();
  fixtures::fillRect(known, 41, 1, 79, 29, -1);  // the right room not seen yet
  NavigationExecutive ex;
  ex.setCostmap(costmapOf(known));
  const Costmap world = inflateOccupancyGrid(twoRooms(), InflationParams());
  fixtures::UnicycleRobot robot;
  robot.pose = {1.0, 1.5, 0.0};
  ex.setGoal({6.0, 1.5, 0.0}, false, 0.0);
  OccupancyGrid seen = twoRooms();
  fixtures::fillRect(seen, 55, 10, 65, 20);  // the goal turns out to be in a pillar
  const DriveResult run = drive(ex, robot, world, 60.0, [&](int step) {
    if (step == 30) ex.setCostmap(costmapOf(seen));
  });
  EXPECT_EQ(run.state, GoalState::kAborted);
  EXPECT_NE(run.reason.find("inside a known obstacle"), std::string::npos) << run.reason;
  EXPECT_NEAR(run.time, 3.0, 0.15);
}

TEST(NavigationExecutive, UnreachableGoalIsAbortedAfterPlannerPatience) {
  OccupancyGrid grid = twoRooms();
  fixtures::fillRect(grid, 40, 0, 40, 30);  // door closed
  NavigationExecutive ex;
  ex.setCostmap(costmapOf(grid));
  fixtures::UnicycleRobot robot;
  robot.pose = {1.0, 1.5, 0.0};
  ex.setGoal({6.0, 1.5, 0.0}, false, 0.0);
  const DriveResult run = drive(ex, robot, *ex.costmap(), 30.0);
  EXPECT_EQ(run.state, GoalState::kAborted);
  EXPECT_NE(run.reason.find("no path"), std::string::npos) << run.reason;
  EXPECT_NEAR(run.time, ex.params().planner_patience, 0.15);
}

TEST(NavigationExecutive, NoProgressIsAborted) {
  ExecutiveParams params;
  params.recovery_rotations = 0;
  NavigationExecutive ex(params);
  ex.setCostmap(costmapOf(twoRooms()));
  fixtures::UnicycleRobot robot;
  robot.pose = {1.0, 1.5, 0.0};
  ex.setGoal({3.0, 1.5, 0.0}, false, 0.0);
  const DriveResult run = drive(ex, robot, *ex.costmap(), 60.0, nullptr, /*robot_moves=*/false);  // stuck wheels
  EXPECT_EQ(run.state, GoalState::kAborted);
  EXPECT_NE(run.reason.find("no progress"), std::string::npos) << run.reason;
  EXPECT_NEAR(run.time, ex.params().progress.timeout, 0.15);
}

TEST(NavigationExecutive, AStalledRobotGivesUpAfterTheRotateRecoveryToo) {
  NavigationExecutive ex;  // one rotate recovery by default
  ex.setCostmap(costmapOf(twoRooms()));
  fixtures::UnicycleRobot robot;
  robot.pose = {1.0, 1.5, 0.0};
  ex.setGoal({3.0, 1.5, 0.0}, false, 0.0);
  const DriveResult run = drive(ex, robot, *ex.costmap(), 120.0, nullptr, /*robot_moves=*/false);
  EXPECT_EQ(run.state, GoalState::kAborted);
  EXPECT_NE(run.reason.find("could not turn on the spot"), std::string::npos) << run.reason;
  EXPECT_NEAR(run.time, 2 * ex.params().progress.timeout, 0.25);
}

TEST(NavigationExecutive, TheRotateRecoveryTurnsOnceAndThenTheGoalIsReached) {
  NavigationExecutive ex;
  ex.setCostmap(costmapOf(twoRooms()));
  fixtures::UnicycleRobot robot;
  robot.pose = {1.0, 1.5, 0.0};
  ex.setGoal({3.0, 1.5, 0.0}, false, 0.0);
  // Wheels blocked for translation for the first 25 s (turning works), free afterwards.
  double t = 0.0, turned = 0.0;
  std::string reasons;
  GoalState state = GoalState::kActive;
  for (; t < 120.0 && state == GoalState::kActive; t += 0.1) {
    const ExecutiveOutput out = ex.step(robot.pose, t);
    state = out.state;
    if (!out.reason.empty()) reasons += out.reason + "; ";
    VelocityCommand cmd = out.cmd;
    if (t < 25.0) cmd.v = 0.0;
    const double yaw = robot.pose.yaw;
    robot.apply(cmd, 0.1, *ex.costmap());
    turned += std::abs(normalizeAngle(robot.pose.yaw - yaw));
  }
  EXPECT_EQ(state, GoalState::kSucceeded) << reasons;
  EXPECT_NE(reasons.find("rotate recovery"), std::string::npos) << reasons;
  EXPECT_GE(turned, 2 * M_PI - 0.2);  // the full turn (plus the small turns of path following)
}

TEST(NavigationExecutive, ReplansWhenTheMapBlocksThePath) {
  // Three rooms' worth of corridor: the direct door gets closed, a second door is open.
  OccupancyGrid grid = twoRooms();
  fixtures::fillRect(grid, 40, 24, 40, 28, 0);  // second door near the top
  NavigationExecutive ex;
  ex.setCostmap(costmapOf(grid));
  OccupancyGrid closed = grid;
  fixtures::fillRect(closed, 40, 11, 40, 18);
  const Costmap world = inflateOccupancyGrid(closed, InflationParams());
  fixtures::UnicycleRobot robot;
  robot.pose = {1.0, 1.5, 0.0};
  ex.setGoal({7.0, 1.5, 0.0}, false, 0.0);
  const DriveResult run = drive(ex, robot, world, 120.0, [&](int step) {
    if (step == 40) ex.setCostmap(costmapOf(closed));
  });
  EXPECT_EQ(run.state, GoalState::kSucceeded) << run.reason;
  EXPECT_GT(robot.min_clearance, 0.2);
  bool blocked_replan = false;
  for (const std::string& r : run.replan_reasons) blocked_replan = blocked_replan || r.find("blocked") != std::string::npos;
  EXPECT_TRUE(blocked_replan);
}

TEST(NavigationExecutive, GoalBeyondTheMapIsPlannedThroughUnknownSpace) {
  OccupancyGrid grid = fixtures::emptyGrid(30, 30);
  NavigationExecutive ex;
  ex.setCostmap(costmapOf(grid));
  std::string reason;
  const std::vector<Point2D> path = ex.makePlan({1.5, 1.5}, {5.0, 1.5}, 0.0, reason);
  ASSERT_FALSE(path.empty()) << reason;
  EXPECT_NEAR(path.back().x, 5.0, 1e-9);
  EXPECT_EQ(ex.state(), GoalState::kIdle);  // make_plan does not start a goal
}

TEST(NavigationExecutive, NewGoalReplacesTheOldOne) {
  NavigationExecutive ex;
  ex.setCostmap(costmapOf(twoRooms()));
  fixtures::UnicycleRobot robot;
  robot.pose = {1.0, 1.5, 0.0};
  ex.setGoal({7.0, 1.5, 0.0}, false, 0.0);
  drive(ex, robot, *ex.costmap(), 2.0);
  ex.setGoal({1.0, 2.5, 0.0}, false, 0.0);  // drive() restarts its clock at 0
  const DriveResult run = drive(ex, robot, *ex.costmap(), 40.0);
  EXPECT_EQ(run.state, GoalState::kSucceeded) << run.reason;
  EXPECT_LE(std::hypot(robot.pose.x - 1.0, robot.pose.y - 2.5), ex.params().xy_goal_tolerance);
}
