#include <gtest/gtest.h>

#include "partial_map/utility.h"

using namespace partial_map;

TEST(Utility, NormalizedDistanceIsEq42) {
  const auto dn = normalizedDistances({2.0, 5.0, 10.0});
  EXPECT_DOUBLE_EQ(dn[0], 0.8);
  EXPECT_DOUBLE_EQ(dn[1], 0.5);
  EXPECT_DOUBLE_EQ(dn[2], 0.0);
}

TEST(Utility, NormalizedGainIsEq43) {
  const auto in = normalizedGains({1.0, 4.0, 2.0});
  EXPECT_DOUBLE_EQ(in[0], 0.25);
  EXPECT_DOUBLE_EQ(in[1], 1.0);
  EXPECT_DOUBLE_EQ(in[2], 0.5);
}

TEST(Utility, DegenerateMaximaDoNotDivideByZero) {
  EXPECT_EQ(normalizedDistances({0.0, 0.0}), (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(normalizedGains({0.0, 0.0}), (std::vector<double>{0.0, 0.0}));
  EXPECT_TRUE(weightedUtility({}, {}, 0.5).empty());
  EXPECT_THROW(weightedUtility({1.0}, {}, 0.5), std::invalid_argument);
}

TEST(Utility, WeightedSumAndAlphaExtremes) {
  // Near with little gain vs far with much gain.
  const std::vector<double> d{1.0, 4.0}, i{1.0, 8.0};
  const auto u = weightedUtility(d, i, 0.5);
  EXPECT_DOUBLE_EQ(u[0], 0.5 * 0.75 + 0.5 * 0.125);
  EXPECT_DOUBLE_EQ(u[1], 0.5 * 0.0 + 0.5 * 1.0);
  const auto only_distance = weightedUtility(d, i, 1.0);
  EXPECT_GT(only_distance[0], only_distance[1]);
  const auto only_gain = weightedUtility(d, i, 0.0);
  EXPECT_LT(only_gain[0], only_gain[1]);
}

TEST(Utility, GainFloorKeepsSmallGainsSmall) {
  // Only pockets left (0.5 and 2 m^2): Eq. 4.3 alone makes the far pocket worth a room and it wins;
  // with a 10 m^2 floor the gains stay small and the near one wins.
  const std::vector<double> d{5.0, 12.0}, i{0.5, 2.0};
  const auto plain = weightedUtility(d, i, 0.5);
  EXPECT_GT(plain[1], plain[0]);
  const auto floored = weightedUtility(d, i, 0.5, 10.0);
  EXPECT_GT(floored[0], floored[1]);
  EXPECT_DOUBLE_EQ(normalizedGains(i, 10.0)[1], 0.2);
}

TEST(Utility, GainFloorBelowTheLargestGainChangesNothing) {
  const std::vector<double> d{5.0, 12.0, 20.0}, i{15.0, 40.0, 80.0};
  EXPECT_EQ(weightedUtility(d, i, 0.5, 10.0), weightedUtility(d, i, 0.5));
  EXPECT_EQ(normalizedGains({0.0, 0.0}, 10.0), (std::vector<double>{0.0, 0.0}));
}
