// on_the_way_pickup.h on hand-made grids: a frontier beside the way to the chosen goal is taken
// first, one behind the robot is not, and one next to the goal but behind a wall is not either.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ascii_grid.h"
#include "partial_map/next_goal_selection.h"
#include "partial_map/on_the_way_pickup.h"
#include "partial_map/strategies/nearest_frontier_strategy.h"

using namespace partial_map;

namespace {
// 4 m x 1.2 m of free floor at 0.1 m (the frontiers are placed by hand: only candidates matter).
std::vector<std::string> hall() {
  std::vector<std::string> rows(12, "#" + std::string(38, '.') + "#");
  rows.front() = rows.back() = std::string(40, '#');
  return rows;
}
Frontier frontierAt(int id, const Cell& c) {
  Frontier f;
  f.id = id;
  f.cells = {c};
  f.candidate = c;
  return f;
}
OnTheWayParams budget(double m, double fraction = 0.0) {
  OnTheWayParams p;
  p.detour_m = m;
  p.detour_fraction = fraction;
  return p;
}
}  // namespace

TEST(OnTheWayPickup, AFrontierBesideTheWayGoesFirst) {
  const auto rows = hall();
  const GridMap g = asciiGrid(rows);
  const Cell robot = at(rows, 2, 6);
  const CostmapParams costmap;
  const PathDistanceField field(g, robot, costmap);
  // 0: the strategy's choice, 3.5 m ahead; 1: 0.3 m off the straight way, 1.3 m ahead; 2: behind.
  const std::vector<Frontier> fs = {frontierAt(0, at(rows, 37, 6)), frontierAt(1, at(rows, 15, 3)),
                                    frontierAt(2, at(rows, 1, 1))};
  EXPECT_EQ(pickUpOnTheWay(g, fs, field, 0, costmap, budget(0.5)), 1);
  // Behind the robot: going there first is a detour of twice its distance, 0.6 m or more.
  const std::vector<Frontier> behind = {fs[0], fs[2]};
  EXPECT_EQ(pickUpOnTheWay(g, behind, field, 0, costmap, budget(0.5)), 0);
  // ... unless the budget grows with the way to the goal: 0.5 m + 20 % of 3.5 m.
  EXPECT_EQ(pickUpOnTheWay(g, behind, field, 0, costmap, budget(0.5, 0.2)), 1);
  // Off (the thesis): the strategy's choice.
  EXPECT_EQ(pickUpOnTheWay(g, fs, field, 0, costmap, OnTheWayParams{}), 0);
}

TEST(OnTheWayPickup, TheNearestOfSeveralOnTheWayGoesFirst) {
  const auto rows = hall();
  const GridMap g = asciiGrid(rows);
  const Cell robot = at(rows, 2, 6);
  const CostmapParams costmap;
  const PathDistanceField field(g, robot, costmap);
  const std::vector<Frontier> fs = {frontierAt(0, at(rows, 37, 6)), frontierAt(1, at(rows, 25, 5)),
                                    frontierAt(2, at(rows, 12, 7)), frontierAt(3, at(rows, 36, 6))};
  EXPECT_EQ(pickUpOnTheWay(g, fs, field, 0, costmap, budget(0.5)), 2);
}

// A wall from the floor up to 0.5 m below the ceiling between the robot's half and the goal's: the
// frontier just left of the wall is 0.5 m from the goal in a straight line, but the way on from it
// goes up round the wall's end and down again.
TEST(OnTheWayPickup, AFrontierBehindAWallNextToTheGoalIsNotOnTheWay) {
  auto rows = hall();
  for (int r = 6; r <= 10; ++r) rows[r][30] = '#';
  const GridMap g = asciiGrid(rows);
  const Cell robot = at(rows, 2, 1);
  const CostmapParams costmap;
  const PathDistanceField field(g, robot, costmap);
  const Cell goal = at(rows, 33, 10), beside = at(rows, 27, 10);
  const std::vector<Frontier> fs = {frontierAt(0, goal), frontierAt(1, beside)};
  ASSERT_LT(field.lengthTo(beside), field.lengthTo(goal));
  // The straight-line bound alone would take it.
  const Point2 a = g.cellCenter(beside), b = g.cellCenter(goal);
  ASSERT_LT(field.lengthTo(beside) + std::hypot(a.x - b.x, a.y - b.y) - field.lengthTo(goal), 0.5);
  EXPECT_EQ(pickUpOnTheWay(g, fs, field, 0, costmap, budget(0.5)), 0);
}

TEST(OnTheWayPickup, OutOfRangeChoiceAndUnreachableGoalAreLeftAlone) {
  const auto rows = hall();
  const GridMap g = asciiGrid(rows);
  const CostmapParams costmap;
  const PathDistanceField field(g, at(rows, 2, 6), costmap);
  const std::vector<Frontier> fs = {frontierAt(0, at(rows, 37, 6)), frontierAt(1, at(rows, 15, 6)),
                                    frontierAt(2, at(rows, 0, 0))};  // 2: a wall cell, unreachable
  EXPECT_EQ(pickUpOnTheWay(g, fs, field, -1, costmap, budget(0.5)), -1);
  EXPECT_EQ(pickUpOnTheWay(g, fs, field, 2, costmap, budget(0.5)), 2);
}

// Only frontiers that see little are picked up: a large one on the way stays the strategy's to order.
TEST(OnTheWayPickup, TheVisibleAreaLimitLeavesLargeFrontiersToTheStrategy) {
  const auto rows = hall();
  const GridMap g = asciiGrid(rows);
  const CostmapParams costmap;
  const PathDistanceField field(g, at(rows, 2, 6), costmap);
  const std::vector<Frontier> fs = {frontierAt(0, at(rows, 37, 6)), frontierAt(1, at(rows, 12, 6)),
                                    frontierAt(2, at(rows, 24, 6))};
  OnTheWayParams p = budget(0.5);
  p.max_visible_unknown_m2 = 10.0;
  // 1 sees 25 m^2: not a pocket; 2 sees 3 m^2: picked up although 1 is nearer.
  EXPECT_EQ(pickUpOnTheWay(g, fs, field, 0, costmap, p, {40.0, 25.0, 3.0}), 2);
  EXPECT_EQ(pickUpOnTheWay(g, fs, field, 0, costmap, p, {40.0, 25.0, 10.0}), 0);  // the limit is exclusive
  // Without values (or a negative one: not computed) nothing is picked up.
  EXPECT_EQ(pickUpOnTheWay(g, fs, field, 0, costmap, p), 0);
  EXPECT_EQ(pickUpOnTheWay(g, fs, field, 0, costmap, p, {40.0, -1.0, -1.0}), 0);
  p.max_visible_unknown_m2 = 0.0;  // no limit
  EXPECT_EQ(pickUpOnTheWay(g, fs, field, 0, costmap, p), 1);
}

namespace {
// Scores the farthest reachable frontier highest, as a weighted sum does when a far room wins.
class FarthestFirst : public ExplorationStrategy {
 public:
  std::string name() const override { return "farthest"; }
  StrategyResult evaluate(const StrategyContext& ctx) override {
    StrategyResult r;
    r.evaluations = initialEvaluations(ctx);
    for (FrontierEvaluation& e : r.evaluations) e.utility = e.distance;
    return r;
  }
};
}  // namespace

// Through selectNextGoal: the goal is the pickup, the result keeps the strategy's argmax beside it.
TEST(OnTheWayPickup, SelectNextGoalReportsTheStrategysChoice) {
  // A corridor open to the unknown at its far end, with a notch of unknown in its wall on the way.
  const std::vector<std::string> rows = {
      "##############################",
      "##########????################",
      "#............................?",
      "#............................?",
      "#............................?",
      "#............................?",
      "##############################",
  };
  const GridMap g = asciiGrid(rows);
  FarthestFirst farthest;
  NextGoalParams p;
  p.frontier.min_size = 2;
  p.goal_clearance.clearance = 0.0;
  const NextGoalResult off = selectNextGoal(g, at(rows, 1, 4), farthest, GoalBlacklist{}, p);
  ASSERT_EQ(off.status, GoalStatus::kGoal);
  ASSERT_EQ(off.frontiers.size(), 2u);
  EXPECT_EQ(off.chosen_frontier_id, off.strategy_choice_id);
  const Point2 far_goal = g.cellCenter(off.goal);
  EXPECT_GT(far_goal.x, 2.5);
  p.on_the_way = budget(0.5);
  const NextGoalResult on = selectNextGoal(g, at(rows, 1, 4), farthest, GoalBlacklist{}, p);
  ASSERT_EQ(on.status, GoalStatus::kGoal);
  EXPECT_EQ(on.strategy_choice_id, off.strategy_choice_id);
  EXPECT_NE(on.chosen_frontier_id, on.strategy_choice_id);
  EXPECT_LT(g.cellCenter(on.goal).x, 1.6);
  // With the visible-area limit and no frontier description asked for, the properties are still
  // computed for the limit: the notch sees a few cells of unknown, well under 10 m^2.
  p.describe_frontiers = false;
  p.on_the_way.max_visible_unknown_m2 = 10.0;
  const NextGoalResult limited = selectNextGoal(g, at(rows, 1, 4), farthest, GoalBlacklist{}, p);
  EXPECT_EQ(limited.chosen_frontier_id, on.chosen_frontier_id);
  p.on_the_way.max_visible_unknown_m2 = 0.01;  // nothing sees that little: no pickup
  const NextGoalResult none = selectNextGoal(g, at(rows, 1, 4), farthest, GoalBlacklist{}, p);
  EXPECT_EQ(none.chosen_frontier_id, none.strategy_choice_id);
}
