#include <gtest/gtest.h>

#include "ascii_grid.h"
#include "partial_map/goal_blacklist.h"
#include "partial_map/next_goal_selection.h"
#include "partial_map/strategies/nearest_frontier_strategy.h"

using namespace partial_map;

TEST(GoalBlacklist, RadiusTest) {
  GoalBlacklist b(0.5);
  EXPECT_FALSE(b.contains({0.0, 0.0}));
  b.add({1.0, 1.0});
  EXPECT_TRUE(b.contains({1.3, 1.4}));   // 0.5 away
  EXPECT_FALSE(b.contains({1.4, 1.4}));  // 0.566 away
  EXPECT_EQ(b.size(), 1u);
}

// Two openings; the near one failed, so the far one must be chosen and the near one dropped.
TEST(GoalBlacklist, FailedFrontierIsNotChosenAgain) {
  const std::vector<std::string> rows = {
      "####################",
      "?..................?",
      "?..................?",
      "?..................?",
      "####################",
  };
  const GridMap g = asciiGrid(rows);
  NearestFrontierStrategy nearest;
  NextGoalParams params;
  params.frontier.min_size = 1;
  params.costmap.robot_radius = 0.0;
  params.costmap.inflation_radius = 0.0;
  const Cell robot = at(rows, 3, 2);
  GoalBlacklist none(0.5);
  const auto first = selectNextGoal(g, robot, nearest, none, params);
  ASSERT_EQ(first.status, GoalStatus::kGoal);
  EXPECT_EQ(first.goal.x, 1);
  GoalBlacklist failed(0.5);
  failed.add(g.cellCenter(first.goal));
  const auto second = selectNextGoal(g, robot, nearest, failed, params);
  ASSERT_EQ(second.status, GoalStatus::kGoal);
  EXPECT_EQ(second.goal.x, 18);
  EXPECT_EQ(second.frontiers.size(), 1u);
  failed.add(g.cellCenter(second.goal));
  EXPECT_EQ(selectNextGoal(g, robot, nearest, failed, params).status, GoalStatus::kNoFrontiers);
}
