// Disc collision and tunnel-free motion: the robot never crosses a one-cell wall,
// whatever the speed or time step, and stops at contact with a stall.
#include <gtest/gtest.h>

#include <random>

#include "stage_like_sim/world/diff_drive_robot.h"
#include "stage_like_sim/world/disc_collision.h"
#include "test_helpers.h"

using namespace stage_like_sim;

// 4 m x 2 m box of 5 cm cells with a one-cell wall at x in [2.0, 2.05].
static GridMap wallWorld() {
  GridMap g(80, 40, 0.05, {0.0, 0.0});
  for (int y = 0; y < 40; ++y) g.set(40, y, true);
  return g;
}

TEST(DiscCollision, ExactDiscVersusSquareTest) {
  const GridMap g = wallWorld();
  const DiscCollisionChecker c(g, 0.2);
  EXPECT_FALSE(c.collides(1.0, 1.0));
  EXPECT_FALSE(c.collides(1.7999, 1.0));  // 0.2001 m from the wall face
  EXPECT_TRUE(c.collides(1.8001, 1.0));
  EXPECT_FALSE(c.collides(2.2501, 1.0));  // the other side
  EXPECT_TRUE(c.collides(2.2499, 1.0));
  EXPECT_TRUE(c.collides(1.0, 0.1999));   // the world edge counts as an obstacle
  EXPECT_FALSE(c.collides(1.0, 0.2001));
}

TEST(DiscCollision, ExactAtCornersNotJustAlongAxes) {
  GridMap g(40, 40, 0.05, {0.0, 0.0});
  g.set(20, 20, true);  // square [1.0, 1.05]^2
  const DiscCollisionChecker c(g, 0.2);
  const double d = 0.2 / M_SQRT2;
  EXPECT_TRUE(c.collides(1.0 - d + 0.001, 1.0 - d + 0.001));
  EXPECT_FALSE(c.collides(1.0 - d - 0.001, 1.0 - d - 0.001));
}

TEST(DiffDrive, NeverTunnelsThroughAOneCellWallAtAnySpeed) {
  const GridMap g = wallWorld();
  const DiscCollisionChecker c(g, 0.2);
  for (double speed : {0.5, 5.0, 50.0, 1000.0}) {
    for (double dt : {0.001, 0.01, 0.1, 1.0}) {
      DriveLimits lim;
      lim.max_linear_speed = speed;
      lim.max_linear_accel = 0;  // instant
      DiffDriveRobot robot(c, {1.0, 1.0, 0.0}, lim, 0.025);
      bool stalled = false;
      const int max_steps = static_cast<int>(std::ceil(1.0 / (speed * dt))) + 5;  // 0.8 m to go
      for (int k = 0; k < max_steps && !stalled; ++k) {
        stalled = robot.step(speed, 0.0, dt);
        ASSERT_LT(robot.pose().x, 2.0) << "tunnelled at speed " << speed << " dt " << dt;
        ASSERT_FALSE(c.collides(robot.pose().x, robot.pose().y));
      }
      EXPECT_TRUE(stalled) << speed << " " << dt;
      EXPECT_NEAR(robot.pose().x, 1.8, 1e-3) << "stops at contact";
      EXPECT_DOUBLE_EQ(robot.linearVelocity(), 0.0);
    }
  }
}

TEST(DiffDrive, DiagonalAndCurvedApproachesAlsoStop) {
  const GridMap g = wallWorld();
  const DiscCollisionChecker c(g, 0.2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> yaw(-1.2, 1.2), w(-3, 3);
  for (int k = 0; k < 200; ++k) {
    DriveLimits lim;
    lim.max_linear_speed = 20;
    lim.max_angular_speed = 5;
    lim.max_linear_accel = 0;
    lim.max_angular_accel = 0;
    DiffDriveRobot robot(c, {1.0, 1.0, yaw(rng)}, lim, 0.025);
    const double wk = w(rng);
    for (int s = 0; s < 50; ++s) {
      robot.step(20.0, wk, 0.05);
      ASSERT_LT(robot.pose().x, 2.0);
      ASSERT_FALSE(c.collides(robot.pose().x, robot.pose().y));
    }
  }
}

TEST(DiffDrive, StalledRobotCanTurnAndBackAway) {
  const GridMap g = wallWorld();
  const DiscCollisionChecker c(g, 0.2);
  DriveLimits lim;
  lim.max_linear_accel = 0;
  lim.max_angular_accel = 0;
  DiffDriveRobot robot(c, {1.7, 1.0, 0.0}, lim, 0.025);
  EXPECT_TRUE(robot.step(1.0, 0.0, 0.5));
  EXPECT_TRUE(robot.step(1.0, 1.0, 0.5));  // still pushing into the wall, but turning
  EXPECT_NEAR(robot.pose().yaw, 0.5, 1e-9);
  robot.step(0.0, -1.0, 0.5);
  EXPECT_FALSE(robot.step(-0.5, 0.0, 1.0));
  EXPECT_NEAR(robot.pose().x, 1.8 - 0.5, 1e-3);
}

TEST(DiffDrive, VelocityAndAccelerationLimitsAndExactArcs) {
  GridMap g(400, 400, 0.05, {-10.0, -10.0});
  const DiscCollisionChecker c(g, 0.2);
  DriveLimits lim;
  lim.max_linear_speed = 0.5;
  lim.max_angular_speed = 1.0;
  lim.max_linear_accel = 1.0;
  lim.max_angular_accel = 0;
  DiffDriveRobot robot(c, {0.0, 0.0, 0.0}, lim, 0.025);
  robot.step(2.0, 0.0, 0.1);
  EXPECT_NEAR(robot.linearVelocity(), 0.1, 1e-12);  // accel-limited
  for (int k = 0; k < 10; ++k) robot.step(2.0, 0.0, 0.1);
  EXPECT_NEAR(robot.linearVelocity(), 0.5, 1e-12);  // speed-limited
  // Full circle at v = 0.5, w = 1 returns to the start of the circle.
  DriveLimits inst;
  inst.max_linear_accel = 0;
  inst.max_angular_accel = 0;
  DiffDriveRobot circ(c, {0.0, 0.0, 0.0}, inst, 0.025);
  for (int k = 0; k < 100; ++k) circ.step(0.5, 1.0, 2 * M_PI / 100);
  EXPECT_NEAR(circ.pose().x, 0.0, 1e-9);
  EXPECT_NEAR(circ.pose().y, 0.0, 1e-9);
}
