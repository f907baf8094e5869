// The launch-line arguments the navigator refuses, each with the line the user reads.
#include <gtest/gtest.h>

#include <limits>

#include "partial_map/run_arguments.h"

using partial_map::checkRunArguments;

TEST(RunArguments, EveryKnownStrategyWithinRangeIsAccepted) {
  for (const char* s : {"nearest", "nbv", "nbv_exp", "layout", "layout_es", "nbv_es", "layout_gain", "layout_room_first"}) {
    EXPECT_EQ(checkRunArguments(s, 0.5, 0.0), "") << s;
    EXPECT_EQ(checkRunArguments(s, 0.0, 7200.0), "") << s;
    EXPECT_EQ(checkRunArguments(s, 1.0, 1.0), "") << s;
  }
}

TEST(RunArguments, UnknownStrategyListsTheKnownOnes) {
  EXPECT_EQ(checkRunArguments("layut", 0.5, 0.0),
            "unknown strategy 'layut' (known: nearest nbv nbv_exp layout layout_es nbv_es layout_gain layout_room_first)");
  EXPECT_EQ(checkRunArguments("", 0.5, 0.0),
            "unknown strategy '' (known: nearest nbv nbv_exp layout layout_es nbv_es layout_gain layout_room_first)");
}

TEST(RunArguments, AlphaOutsideTheUnitInterval) {
  EXPECT_EQ(checkRunArguments("nbv", 1.5, 0.0), "alpha must be in [0, 1], got 1.5");
  EXPECT_EQ(checkRunArguments("nbv", -0.1, 0.0), "alpha must be in [0, 1], got -0.1");
  EXPECT_EQ(checkRunArguments("nbv", std::numeric_limits<double>::quiet_NaN(), 0.0),
            "alpha must be in [0, 1], got nan");
}

TEST(RunArguments, NegativeTimeLimit) {
  EXPECT_EQ(checkRunArguments("nbv", 0.5, -10.0), "time_limit must be >= 0 simulated seconds (0 = none), got -10");
}
