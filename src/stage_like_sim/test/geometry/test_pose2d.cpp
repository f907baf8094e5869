#include <gtest/gtest.h>

#include <cmath>

#include "stage_like_sim/geometry/pose2d.h"

using stage_like_sim::Pose2D;
using namespace stage_like_sim;

TEST(Pose2D, NormalizeAngleWrapsIntoHalfOpenInterval) {
  EXPECT_NEAR(normalizeAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(normalizeAngle(-3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(normalizeAngle(2 * M_PI + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(normalizeAngle(-0.25), -0.25, 1e-12);
}

TEST(Pose2D, ComposeWithInverseIsIdentity) {
  const Pose2D p{1.5, -2.0, 2.5};
  const Pose2D i = compose(p, inverse(p));
  EXPECT_NEAR(i.x, 0.0, 1e-12);
  EXPECT_NEAR(i.y, 0.0, 1e-12);
  EXPECT_NEAR(i.yaw, 0.0, 1e-12);
}

TEST(Pose2D, ComposeRotatesTheSecondPose) {
  const Pose2D a{1.0, 0.0, M_PI / 2};
  const Pose2D b{2.0, 0.0, 0.1};
  const Pose2D c = compose(a, b);
  EXPECT_NEAR(c.x, 1.0, 1e-12);
  EXPECT_NEAR(c.y, 2.0, 1e-12);
  EXPECT_NEAR(c.yaw, M_PI / 2 + 0.1, 1e-12);
  const Pose2D d = between(a, c);
  EXPECT_NEAR(d.x, b.x, 1e-12);
  EXPECT_NEAR(d.y, b.y, 1e-12);
  EXPECT_NEAR(d.yaw, b.yaw, 1e-12);
}
