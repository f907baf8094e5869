#include <gtest/gtest.h>

#include <cmath>

#include "stage_like_sim/world/world_simulation_config.h"

using namespace stage_like_sim;

TEST(WorldSimulationConfig, TheRangerAndTheRobotsBoundsWhereTheWorldGivesThem) {
  WorldDescription w;
  w.interval_sim = 0.2;
  w.robot.max_linear_speed = 0.7;
  w.robot.max_angular_accel = 2.0;
  w.robot.odom_error = {0.03, 0.04, 0.05};
  RangerSpec laser;
  laser.range_min = 0.1;
  laser.range_max = 5.6;
  laser.fov = M_PI / 2;
  laser.samples = 90;
  laser.pose = {0.1, 0.0, 0.0};
  const SimulationConfig c = worldSimulationConfig(w, &laser);
  EXPECT_DOUBLE_EQ(c.laser.range_max, 5.6);
  EXPECT_EQ(c.laser.samples, 90);
  EXPECT_DOUBLE_EQ(c.laser.mount.x, 0.1);
  EXPECT_DOUBLE_EQ(c.laser.noise_sigma, LaserConfig().noise_sigma);  // not given: the default
  EXPECT_DOUBLE_EQ(c.laser_rate, 5.0);
  EXPECT_DOUBLE_EQ(c.limits.max_linear_speed, 0.7);
  EXPECT_DOUBLE_EQ(c.limits.max_angular_speed, DriveLimits().max_angular_speed);
  EXPECT_DOUBLE_EQ(c.limits.max_angular_accel, 2.0);
  EXPECT_DOUBLE_EQ(c.odom_noise.error_yaw, 0.05);
  EXPECT_EQ(simulationConfigProblem(c), "");
  laser.noise_sigma = 0.0;
  EXPECT_DOUBLE_EQ(worldSimulationConfig(w, &laser).laser.noise_sigma, 0.0);
}

TEST(WorldSimulationConfig, NoRangerGivesTheDefaultLaser) {
  const SimulationConfig c = worldSimulationConfig(WorldDescription(), nullptr);
  EXPECT_EQ(c.laser.samples, LaserConfig().samples);
  EXPECT_DOUBLE_EQ(c.odom_noise.error_x, OdometryNoise().error_x);
  EXPECT_EQ(simulationConfigProblem(c), "");
}

TEST(WorldSimulationConfig, ProblemsAreNamed) {
  const SimulationConfig ok = worldSimulationConfig(WorldDescription(), nullptr);
  SimulationConfig c = ok;
  c.laser.samples = 0;
  EXPECT_NE(simulationConfigProblem(c).find("sample"), std::string::npos);
  c = ok;
  c.laser.range_min = c.laser.range_max;
  EXPECT_NE(simulationConfigProblem(c).find("range"), std::string::npos);
  c = ok;
  c.laser.fov = 2 * M_PI + 0.01;
  EXPECT_NE(simulationConfigProblem(c).find("field of view"), std::string::npos);
  c = ok;
  c.physics_dt = std::nan("");
  EXPECT_NE(simulationConfigProblem(c).find("rates"), std::string::npos);
  c = ok;
  c.limits.max_angular_speed = 0.0;
  EXPECT_NE(simulationConfigProblem(c).find("speed"), std::string::npos);
}
