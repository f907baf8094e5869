#include <gtest/gtest.h>

#include <stdexcept>

#include "stage_like_sim/world/pose_text.h"

using namespace stage_like_sim;

TEST(PoseText, CommasOrSpacesAndAnOptionalYaw) {
  const auto a = parsePoseText("1.5,-2,0.25");
  ASSERT_TRUE(a.has_value());
  EXPECT_DOUBLE_EQ(a->x, 1.5);
  EXPECT_DOUBLE_EQ(a->y, -2.0);
  EXPECT_DOUBLE_EQ(a->yaw, 0.25);
  const auto b = parsePoseText(" 3 4 ");
  ASSERT_TRUE(b.has_value());
  EXPECT_DOUBLE_EQ(b->y, 4.0);
  EXPECT_DOUBLE_EQ(b->yaw, 0.0);
}

TEST(PoseText, BlankIsNotGivenAndAnythingElseIsRefused) {
  EXPECT_FALSE(parsePoseText("").has_value());
  EXPECT_FALSE(parsePoseText("  ").has_value());
  EXPECT_THROW(parsePoseText("1,2,x"), std::invalid_argument);
  EXPECT_THROW(parsePoseText("1"), std::invalid_argument);
  EXPECT_THROW(parsePoseText("1,2,3,4"), std::invalid_argument);
  try {
    parsePoseText("a,b");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "'a,b' is not x,y,yaw");
  }
}

TEST(PoseText, ValuesNeedTwoOrThree) {
  EXPECT_DOUBLE_EQ(poseFromValues({1, 2, 3}).yaw, 3.0);
  EXPECT_DOUBLE_EQ(poseFromValues({1, 2}).yaw, 0.0);
  EXPECT_THROW(poseFromValues({}), std::invalid_argument);
  EXPECT_THROW(poseFromValues({1, 2, 3, 4}), std::invalid_argument);
}
