#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "stage_like_sim/geometry/rigid_fit.h"

using namespace stage_like_sim;

TEST(RigidFit, RecoversAKnownRotationAndOffset) {
  const Pose2D truth{1.5, -2.0, 0.3};
  std::vector<Point2D> from, to;
  for (int i = 0; i < 20; ++i) {
    const Point2D p{0.7 * i - 3.0, std::sin(0.5 * i) * 4.0};
    from.push_back(p);
    to.push_back(transformPoint(truth, p));
  }
  const RigidFit fit = fitRigidTransform(from, to);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.transform.x, 1.5, 1e-9);
  EXPECT_NEAR(fit.transform.y, -2.0, 1e-9);
  EXPECT_NEAR(fit.transform.yaw, 0.3, 1e-12);
  EXPECT_LT(fit.residual_max, 1e-9);
}

// A small rotation about the start (the gauge error of a SLAM map) is recovered under noise, and
// the residual is the noise, not the lever arm of the rotation.
TEST(RigidFit, SeparatesAGlobalRotationFromNoise) {
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.02);
  const Pose2D rotation{0.0, 0.0, 0.003};
  std::vector<Point2D> from, to;
  for (int i = 0; i < 400; ++i) {
    const Point2D p{0.2 * (i % 40) * 5.0, 1.0 * (i / 40) * 5.0};  // a 40 x 50 m area
    const Point2D q = transformPoint(rotation, p);
    from.push_back(p);
    to.push_back({q.x + noise(rng), q.y + noise(rng)});
  }
  const RigidFit fit = fitRigidTransform(from, to);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.transform.yaw, 0.003, 3e-4);
  EXPECT_LT(fit.residual_mean, 0.035);  // the noise's mean norm is 0.025 m; the rotation moved points up to 0.19 m
}

TEST(RigidFit, RefusesTooFewOrMismatchedPoints) {
  EXPECT_FALSE(fitRigidTransform({}, {}).valid);
  EXPECT_FALSE(fitRigidTransform({{1.0, 2.0}}, {{1.0, 2.0}}).valid);
  EXPECT_FALSE(fitRigidTransform({{1.0, 2.0}, {3.0, 4.0}}, {{1.0, 2.0}}).valid);
  // Two identical points: the rotation is undetermined and left at zero, the offset still fits.
  const RigidFit same = fitRigidTransform({{1.0, 1.0}, {1.0, 1.0}}, {{2.0, 3.0}, {2.0, 3.0}});
  ASSERT_TRUE(same.valid);
  EXPECT_DOUBLE_EQ(same.transform.yaw, 0.0);
  EXPECT_NEAR(same.transform.x, 1.0, 1e-12);
  EXPECT_NEAR(same.transform.y, 2.0, 1e-12);
}
