#include <gtest/gtest.h>

#include "partial_map/repeated_goal_detector.h"

using namespace partial_map;

TEST(RepeatedGoalDetector, TheSecondVisitNearTheSamePlaceIsARepeat) {
  RepeatedGoalDetector d(0.5, 2);
  EXPECT_FALSE(d.reached({1.0, 1.0}));
  EXPECT_FALSE(d.reached({3.0, 1.0}));  // another place
  EXPECT_TRUE(d.reached({1.3, 1.2}));   // 0.36 m from the first
  EXPECT_TRUE(d.reached({1.0, 1.0}));
}

TEST(RepeatedGoalDetector, ThresholdAndDisabled) {
  RepeatedGoalDetector three(0.5, 3);
  EXPECT_FALSE(three.reached({0, 0}));
  EXPECT_FALSE(three.reached({0.1, 0}));
  EXPECT_TRUE(three.reached({0, 0.1}));
  RepeatedGoalDetector off(0.5, 0);
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(off.reached({0, 0}));
}
