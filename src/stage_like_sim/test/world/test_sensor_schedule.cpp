// Sensor events on the fixed physics step: exact multiples of the period for as long as runs last.
#include <gtest/gtest.h>

#include <cmath>

#include "stage_like_sim/world/sensor_schedule.h"

using stage_like_sim::SensorSchedule;

// Fires exactly at every `every`-th step of `dt` for `steps` steps, never in between.
static void expectEveryNthStep(double rate, double dt, int every, long steps) {
  SensorSchedule s(rate);
  long fired = 0;
  for (long k = 1; k <= steps; ++k) {
    const bool due = s.due(static_cast<double>(k) * dt);
    ASSERT_EQ(due, k % every == 0) << "rate " << rate << " Hz, step " << k << " (t = " << k * dt << " s)";
    fired += due;
  }
  EXPECT_EQ(fired, steps / every);
}

TEST(SensorSchedule, OdometryStaysOnItsGridForThreeSimulatedHours) {
  // Accumulating 1/rate slipped 20 Hz odometry by one physics step at 2684.51 s.
  expectEveryNthStep(20.0, 0.01, 5, 3L * 3600 * 100);
}

TEST(SensorSchedule, ScansStayOnTheirGridForThreeSimulatedHours) { expectEveryNthStep(10.0, 0.01, 10, 3L * 3600 * 100); }

TEST(SensorSchedule, RateNotDividingThePhysicsRateFiresAtTheFirstStepAfterEachPeriod) {
  SensorSchedule s(7.0);
  int fired = 0;
  for (int k = 1; k <= 100000; ++k) {
    const double t = k * 0.01;
    if (s.due(t)) {
      ++fired;
      // The first step at or after fired / 7 s.
      EXPECT_GE(t + 1e-9, fired / 7.0);
      EXPECT_LT(t - 0.01 + 1e-9, fired / 7.0);
    }
  }
  EXPECT_EQ(fired, 7000);
}

TEST(SensorSchedule, RateAbovePhysicsRateFiresEveryStep) {
  SensorSchedule s(250.0);
  for (int k = 1; k <= 1000; ++k) EXPECT_TRUE(s.due(k * 0.01));
}

TEST(SensorSchedule, RejectsNonPositiveRates) {
  EXPECT_THROW(SensorSchedule(0.0), std::invalid_argument);
  EXPECT_THROW(SensorSchedule(-1.0), std::invalid_argument);
  EXPECT_THROW(SensorSchedule(std::nan("")), std::invalid_argument);
}
