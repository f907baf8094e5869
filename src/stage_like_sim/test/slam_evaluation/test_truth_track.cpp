#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stage_like_sim/slam_evaluation/truth_track.h"

using namespace stage_like_sim;
using namespace stage_like_sim::slam_evaluation;

TEST(TruthTrack, InterpolatesBetweenSamplesAndRefusesOutsideTheSpan) {
  std::vector<StampedPose> track = {{2.0, {2.0, 0.0, 0.0}}, {1.0, {0.0, 1.0, 0.0}}};
  sortByStamp(&track);
  ASSERT_DOUBLE_EQ(track.front().t, 1.0);
  Pose2D p;
  ASSERT_TRUE(truthAt(track, 1.25, &p));
  EXPECT_DOUBLE_EQ(p.x, 0.5);
  EXPECT_DOUBLE_EQ(p.y, 0.75);
  ASSERT_TRUE(truthAt(track, 1.0, &p));  // the first sample exactly
  EXPECT_DOUBLE_EQ(p.y, 1.0);
  EXPECT_FALSE(truthAt(track, 0.99, &p));
  EXPECT_FALSE(truthAt(track, 2.01, &p));
  EXPECT_FALSE(truthAt({}, 1.0, &p));
}

// Across +-pi the heading goes the short way round, not through 0.
TEST(TruthTrack, YawInterpolatesAcrossPi) {
  const std::vector<StampedPose> track = {{0.0, {0.0, 0.0, M_PI - 0.1}}, {1.0, {0.0, 0.0, -M_PI + 0.1}}};
  Pose2D p;
  ASSERT_TRUE(truthAt(track, 0.5, &p));
  EXPECT_NEAR(std::fabs(p.yaw), M_PI, 1e-9);
  ASSERT_TRUE(truthAt(track, 0.25, &p));
  EXPECT_NEAR(p.yaw, M_PI - 0.05, 1e-9);
}
