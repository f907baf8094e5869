#include <gtest/gtest.h>

#include <cmath>

#include "stage_like_sim/slam_evaluation/pose_error_stats.h"

using namespace stage_like_sim;
using namespace stage_like_sim::slam_evaluation;

TEST(PoseErrorStats, MeanAndMaximumOfPositionAndWrappedHeading) {
  PoseErrorStats s;
  s.add({3.0, 4.0, 0.1}, {0.0, 0.0, 0.0});               // 5 m, 0.1 rad
  s.add({1.0, 0.0, M_PI - 0.1}, {0.0, 0.0, -M_PI + 0.1});  // 1 m, 0.2 rad across pi
  EXPECT_EQ(s.n, 2u);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_NEAR(s.max_yaw, 0.2, 1e-12);
  EXPECT_EQ(s.json(), "{\"samples\": 2, \"mean_m\": 3.0000, \"max_m\": 5.0000, \"mean_yaw_rad\": 0.15000, "
                      "\"max_yaw_rad\": 0.20000}");
}

TEST(PoseErrorStats, EmptyReportsZeros) {
  EXPECT_EQ(PoseErrorStats().json(), "{\"samples\": 0, \"mean_m\": 0.0000, \"max_m\": 0.0000, \"mean_yaw_rad\": "
                                     "0.00000, \"max_yaw_rad\": 0.00000}");
}
