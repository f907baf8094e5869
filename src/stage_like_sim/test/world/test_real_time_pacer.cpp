#include <gtest/gtest.h>

#include "stage_like_sim/world/real_time_pacer.h"

using stage_like_sim::RealTimePacer;

TEST(RealTimePacer, AStepRunsWhenItsEndIsDue) {
  RealTimePacer p(10.0, 0.5);
  p.anchor(100.0, 0.0);
  // The step 0 -> 0.01 s ends 0.001 wall s after the anchor at 10x.
  EXPECT_NEAR(p.check(100.0, 0.0, 0.01).wait, 0.001, 1e-12);
  EXPECT_EQ(p.check(100.002, 0.0, 0.01).wait, 0.0);
  const RealTimePacer::Decision late = p.check(100.2, 1.0, 0.01);  // 0.099 s late: within the lag
  EXPECT_EQ(late.wait, 0.0);
  EXPECT_FALSE(late.fell_behind);
}

TEST(RealTimePacer, FarBehindItStartsAgainFromThePresent) {
  RealTimePacer p(10.0, 0.5);
  p.anchor(0.0, 0.0);
  EXPECT_TRUE(p.check(2.0, 1.0, 0.01).fell_behind);  // due at 0.101 s, now 2 s
  // Re-anchored at (2.0, 1.0): the next step is due 0.001 s later, not at once.
  EXPECT_NEAR(p.check(2.0, 1.0, 0.01).wait, 0.001, 1e-9);
}

TEST(RealTimePacer, ZeroMeansAsFastAsPossible) {
  RealTimePacer p(0.0, 0.5);
  p.anchor(0.0, 0.0);
  const RealTimePacer::Decision d = p.check(0.0, 1e6, 0.01);
  EXPECT_EQ(d.wait, 0.0);
  EXPECT_FALSE(d.fell_behind);
}
