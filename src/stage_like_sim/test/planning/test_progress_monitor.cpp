// Stuck detection: moving resets the clock; spinning on the spot only counts while turning to the
// goal heading; the timeout fires after exactly its duration.
#include <gtest/gtest.h>

#include "stage_like_sim/planning/progress_monitor.h"

using namespace stage_like_sim;  // shared geometry (Pose2D, Point2D, normalizeAngle)
using namespace stage_like_sim::planning;

TEST(ProgressMonitor, TimesOutWhenStill) {
  ProgressMonitor m;  // 20 s, 0.2 m
  m.reset({0, 0, 0}, 0.0);
  EXPECT_TRUE(m.update({0.05, 0, 0}, 19.9));
  EXPECT_FALSE(m.update({0.1, 0, 0}, 20.0));
}

TEST(ProgressMonitor, MovingResetsTheClock) {
  ProgressMonitor m;
  m.reset({0, 0, 0}, 0.0);
  EXPECT_TRUE(m.update({0.25, 0, 0}, 15.0));
  EXPECT_TRUE(m.update({0.3, 0, 0}, 34.0));
  EXPECT_FALSE(m.update({0.3, 0, 0}, 35.0));
}

TEST(ProgressMonitor, SpinningCountsOnlyWhenTurningToTheGoalHeading) {
  ProgressMonitor spinning;
  spinning.reset({0, 0, 0}, 0.0);
  for (int i = 1; i <= 30; ++i) {
    const bool ok = spinning.update({0, 0, normalizeAngle(i * 1.0)}, i * 1.0);
    if (i < 20) EXPECT_TRUE(ok);
    else EXPECT_FALSE(ok);
  }
  ProgressMonitor turning;
  turning.reset({0, 0, 0}, 0.0);
  for (int i = 1; i <= 30; ++i) EXPECT_TRUE(turning.update({0, 0, normalizeAngle(i * 1.0)}, i * 1.0, true));
}

TEST(ProgressMonitor, ClockGoingBackwardsRestarts) {
  ProgressMonitor m;
  m.reset({0, 0, 0}, 100.0);
  EXPECT_TRUE(m.update({0, 0, 0}, 5.0));  // bag loop / simulator restart
  EXPECT_TRUE(m.update({0, 0, 0}, 24.0));
  EXPECT_FALSE(m.update({0, 0, 0}, 25.0));
}
