#include <cmath>

#include <gtest/gtest.h>

#include "partial_map/localization_error.h"

using namespace partial_map;

TEST(LocalizationError, WorldPoseInTheStartFrame) {
  const Pose2 start{2.0, 1.0, M_PI / 2};
  // One metre along the world's +y from the start is one metre straight ahead of the robot.
  const Pose2 p = worldToStartFrame(start, {2.0, 2.0, M_PI / 2});
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
  EXPECT_NEAR(p.yaw, 0.0, 1e-12);
  const Pose2 q = worldToStartFrame(start, {1.0, 1.0, -M_PI / 2});  // one metre to the robot's left
  EXPECT_NEAR(q.x, 0.0, 1e-12);
  EXPECT_NEAR(q.y, 1.0, 1e-12);
  EXPECT_NEAR(std::fabs(q.yaw), M_PI, 1e-12);
}

TEST(LocalizationError, MeanRmsMaxFinalAndYaw) {
  LocalizationErrorStats stats;
  EXPECT_FALSE(stats.summary().has_value());
  stats.add({0, 0, 0}, {0.3, 0.4, 0.1});   // 0.5 m
  stats.add({1, 1, 3.1}, {1, 1, -3.1});    // 0 m, yaw error wraps to 0.083 rad
  stats.add({2, 0, 0}, {2.1, 0, 0});       // 0.1 m
  const auto s = stats.summary();
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->samples, 3u);
  EXPECT_NEAR(s->mean_m, 0.2, 1e-12);
  EXPECT_NEAR(s->rms_m, std::sqrt((0.25 + 0.01) / 3), 1e-12);
  EXPECT_NEAR(s->max_m, 0.5, 1e-12);
  EXPECT_NEAR(s->final_m, 0.1, 1e-12);
  EXPECT_NEAR(s->max_yaw_rad, 0.1, 1e-12);
}
