#include <gtest/gtest.h>

#include "ascii_grid.h"
#include "partial_map/goal_clearance.h"
#include "partial_map/next_goal_selection.h"
#include "partial_map/strategies/nearest_frontier_strategy.h"

using namespace partial_map;

namespace {
CostmapParams costmap() { return CostmapParams{}; }  // robot 0.2 m, inflation 0.4 m
}  // namespace

TEST(GoalClearance, CandidateWithClearanceStays) {
  const GridMap g = GridMap::filled(12, 12, 0.1, 0);
  const PathDistanceField f(g, {0, 0}, costmap());
  Cell out{-1, -1};
  ASSERT_TRUE(cellWithClearance(g, f, {6, 6}, GoalClearanceParams{}, &out));
  EXPECT_EQ(out, (Cell{6, 6}));
}

TEST(GoalClearance, CandidateAgainstAWallMovesToTheNearestCellWithClearance) {
  GridMap g = GridMap::filled(12, 9, 0.1, 0);
  for (int x = 0; x < 12; ++x) g.set(x, 0, 100);  // a wall along the bottom row
  const PathDistanceField f(g, {6, 8}, costmap());
  EXPECT_NEAR(f.clearanceAt({5, 1}), 0.1, 1e-9);
  Cell out;
  ASSERT_TRUE(cellWithClearance(g, f, {5, 1}, GoalClearanceParams{0.3, 1.0}, &out));
  EXPECT_EQ(out, (Cell{5, 3}));  // two cells up: the first with 0.3 m to the wall
}

TEST(GoalClearance, UnreachableCellsAreNotChosen) {
  const std::vector<std::string> rows = {
      "#...#........",
      "#...#........",
      "#...#........",
      "#...#........",
      "#...#........",
  };
  const GridMap g = asciiGrid(rows);
  const GoalClearanceParams p{0.3, 1.0};
  // From inside the 3-cell-wide pocket no cell has 0.3 m clearance, and the open side beyond the
  // wall (0.4 m away) is not reachable: no goal, the candidate is left as it was.
  const PathDistanceField from_pocket(g, at(rows, 1, 2), costmap());
  Cell out{-7, -7};
  EXPECT_FALSE(cellWithClearance(g, from_pocket, at(rows, 3, 2), p, &out));
  EXPECT_EQ(out, (Cell{-7, -7}));
  // From the open side the same cells are reachable: a candidate against the wall moves out.
  const PathDistanceField from_open(g, at(rows, 10, 2), costmap());
  ASSERT_TRUE(cellWithClearance(g, from_open, at(rows, 5, 2), p, &out));
  EXPECT_EQ(out, at(rows, 7, 2));
}

TEST(GoalClearance, SearchRadiusBoundsTheMove) {
  GridMap g = GridMap::filled(12, 9, 0.1, 0);
  for (int x = 0; x < 12; ++x) g.set(x, 0, 100);
  const PathDistanceField f(g, {6, 8}, costmap());
  Cell out{-1, -1};
  EXPECT_FALSE(cellWithClearance(g, f, {5, 1}, GoalClearanceParams{0.3, 0.15}, &out));
  EXPECT_TRUE(cellWithClearance(g, f, {5, 1}, GoalClearanceParams{0.3, 0.2}, &out));
}

TEST(GoalClearance, ZeroClearanceKeepsTheMiddleCells) {
  GridMap g = GridMap::filled(12, 9, 0.1, 0);
  for (int x = 0; x < 12; ++x) g.set(x, 0, 100);
  const PathDistanceField f(g, {6, 8}, costmap());
  std::vector<Frontier> frontiers(1);
  frontiers[0].candidate = {5, 1};
  EXPECT_EQ(moveCandidatesToClearance(g, f, GoalClearanceParams{0.0, 1.0}, &frontiers), 0);
  EXPECT_EQ(frontiers[0].candidate, (Cell{5, 1}));
  EXPECT_EQ(moveCandidatesToClearance(g, f, GoalClearanceParams{0.3, 1.0}, &frontiers), 1);
  EXPECT_EQ(frontiers[0].candidate, (Cell{5, 3}));
}

TEST(GoalClearance, NextGoalOfAFrontierAlongAWallHasClearance) {
  // A corridor whose unknown end is a 3-cell opening next to the right wall: the frontier's
  // middle cell touches the wall, the goal is moved to where the robot fits.
  const std::vector<std::string> rows = {
      "##########",
      "#........#",
      "#........#",
      "#........#",
      "#........#",
      "#........#",
      "#.....???#",
      "#.....####",
  };
  const GridMap g = asciiGrid(rows);
  NearestFrontierStrategy nearest;
  NextGoalParams params;
  params.frontier.min_size = 2;
  const NextGoalResult without = [&] {
    NextGoalParams p = params;
    p.goal_clearance.clearance = 0.0;
    return selectNextGoal(g, at(rows, 2, 2), nearest, GoalBlacklist(0.5), p);
  }();
  const NextGoalResult with = selectNextGoal(g, at(rows, 2, 2), nearest, GoalBlacklist(0.5), params);
  ASSERT_EQ(without.status, GoalStatus::kGoal);
  ASSERT_EQ(with.status, GoalStatus::kGoal);
  const PathDistanceField f(g, at(rows, 2, 2), params.costmap);
  EXPECT_LT(f.clearanceAt(without.goal), 0.3);
  EXPECT_GE(f.clearanceAt(with.goal) + 1e-9, 0.3);
  EXPECT_EQ(with.candidates_moved, 1);
}

TEST(GoalClearance, GoalsArePulledBackFromTheUnknownWhenThereIsRoom) {
  // Known free below row 6, unknown above: a frontier cell on row 5 moves 2 cells back (0.3 m
  // from the nearest unknown cell), straight down.
  GridMap g = GridMap::filled(15, 12, 0.1, 0);
  for (int y = 6; y < 12; ++y)
    for (int x = 0; x < 15; ++x) g.set(x, y, -1);
  const PathDistanceField f(g, {7, 0}, costmap());
  Cell out;
  ASSERT_TRUE(cellWithClearance(g, f, {7, 5}, GoalClearanceParams{0.3, 1.0, 0.3}, &out));
  EXPECT_EQ(out, (Cell{7, 3}));  // row 3: 0.3 m from row 6, the first row no unknown cell is closer to
  ASSERT_TRUE(cellWithClearance(g, f, {7, 5}, GoalClearanceParams{0.3, 1.0, 0.0}, &out));
  EXPECT_EQ(out, (Cell{7, 5}));  // off: the frontier cell itself
}

TEST(GoalClearance, WithoutRoomTheUnknownClearanceIsDropped) {
  // Only two free rows between a wall and the unknown: no cell is 0.3 m from both, so the
  // occupied clearance alone decides (here nothing qualifies: the candidate stays).
  GridMap g = GridMap::filled(15, 12, 0.1, 0);
  for (int x = 0; x < 15; ++x) g.set(x, 0, 100);
  for (int y = 5; y < 12; ++y)
    for (int x = 0; x < 15; ++x) g.set(x, y, -1);
  const PathDistanceField f(g, {7, 3}, costmap());
  Cell out;
  ASSERT_TRUE(cellWithClearance(g, f, {7, 4}, GoalClearanceParams{0.3, 1.0, 0.3}, &out));
  EXPECT_EQ(out, (Cell{7, 4}));  // row 4: 0.4 m from the wall; no row is also 0.3 m from the unknown
}

TEST(GoalClearance, ABlacklistedMovedCandidateIsNotHandedOutAgain) {
  // An open room whose top rows are unknown: the goal is kept 0.8 m back from the unknown, so it
  // lies farther than the blacklist radius (0.5 m) from every frontier cell and blacklisting the
  // goal excludes none of them; the candidate itself must be excluded.
  GridMap g = GridMap::filled(20, 20, 0.1, 0);
  for (int y = 15; y < 20; ++y)
    for (int x = 0; x < 20; ++x) g.set(x, y, -1);
  NearestFrontierStrategy nearest;
  NextGoalParams params;
  params.goal_clearance = GoalClearanceParams{0.3, 1.0, 0.8};
  const NextGoalResult first = selectNextGoal(g, {10, 1}, nearest, GoalBlacklist(0.5), params);
  ASSERT_EQ(first.status, GoalStatus::kGoal);
  EXPECT_LE(first.goal.y, 7);  // 0.8 m below the unknown rows
  GoalBlacklist blacklist(0.5);
  blacklist.add(g.cellCenter(first.goal));
  const NextGoalResult again = selectNextGoal(g, {10, 1}, nearest, blacklist, params);
  EXPECT_EQ(again.status, GoalStatus::kNoFrontiers) << again.message;
}
