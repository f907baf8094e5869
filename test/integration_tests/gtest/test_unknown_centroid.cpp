#include <gtest/gtest.h>
#include "integration_tests/unknown_centroid.h"

using integration_tests::unknownCentroid;

TEST(UnknownCentroid, MeanOfUnknownCells) {
  // 3x2 grid, unknown at (col 0,row 0) and (col 2,row 1).
  std::vector<int8_t> g = {-1, 0, 100, 0, 0, -1};
  auto c = unknownCentroid(g, 3, 2);
  ASSERT_TRUE(c.found);
  EXPECT_DOUBLE_EQ(c.col, 1.0);
  EXPECT_DOUBLE_EQ(c.row, 0.5);
}

TEST(UnknownCentroid, NoneWhenFullyKnownOrMalformed) {
  EXPECT_FALSE(unknownCentroid({0, 100, 0, 0}, 2, 2).found);
  EXPECT_FALSE(unknownCentroid({-1, -1, -1}, 2, 2).found);  // size mismatch
  EXPECT_FALSE(unknownCentroid({}, 0, 0).found);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
