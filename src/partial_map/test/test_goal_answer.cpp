// What the navigator reads off a next_goal answer (goal_answer.h): the chosen frontier's distance
// to the goal, goals.csv's choice columns and the decisions.jsonl entry with its map crop.
#include <gtest/gtest.h>

#include <cmath>

#include "partial_map/goal_answer.h"

using namespace partial_map;

namespace {
GoalAnswer answer() {
  GoalAnswer a;
  a.ok = true;
  a.robot = {0.0, 0.0};
  a.map_resolution = 0.05f;
  a.goal.position = {3.0, 4.0};
  a.chosen_frontier_id = 7;
  AnswerFrontier other{2, {{10.0, 10.0}}, {10.0, 10.0}};
  AnswerFrontier chosen{7, {{3.0, 4.5}, {3.0, 4.2}, {3.1, 4.6}}, {3.0, 4.2}};
  a.frontiers = {other, chosen};
  a.gains = {{1.0, 0.1, true}, {5.0, 0.9, true}};
  AnswerProperties p;
  p.properties.frontier_id = 7;
  p.properties.path_distance_m = 6.5;
  p.properties.footprint_reachable = false;
  a.properties = {AnswerProperties{}, p};
  return a;
}
}  // namespace

TEST(GoalAnswer, ChosenFrontierDistanceIsToItsNearestCell) {
  const GoalAnswer a = answer();
  EXPECT_NEAR(chosenFrontierDistance(a), 0.2, 1e-9);
  GoalAnswer none = a;
  none.chosen_frontier_id = 99;
  EXPECT_DOUBLE_EQ(chosenFrontierDistance(none), -1.0);
  EXPECT_NEAR(distanceToFrontierCells(a.frontiers, {10.0, 9.0}), 1.0, 1e-9);
  EXPECT_TRUE(std::isinf(distanceToFrontierCells({}, {0.0, 0.0})));
}

// The wordings of layout_early_stop.cpp, layout_strategy.cpp and layout_service_client.cpp, each to its key.
TEST(GoalAnswer, FallbackReasonsHaveShortStableKeys) {
  EXPECT_EQ(fallbackReasonKey("no layout service configured"), "no_layout_service");
  EXPECT_EQ(fallbackReasonKey("no reachable frontier tied to a partial room"), "no_partial_room");
  EXPECT_EQ(fallbackReasonKey("layout service failed: no answer from /map_analyzer/predict_layout within 5.000000 s"),
            "layout_timeout");
  EXPECT_EQ(fallbackReasonKey("layout service failed: the call to /map_analyzer/predict_layout failed (node down or "
                              "crashed)"),
            "layout_call_failed");
  EXPECT_EQ(fallbackReasonKey("layout service failed: map_analyzer refused the request: map too small, no answer from "
                              "it within reach"),
            "layout_refused");
  EXPECT_EQ(fallbackReasonKey("layout service failed: no map given to the layout client"), "layout_no_map");
  EXPECT_EQ(fallbackReasonKey("layout service failed: timed out after 5 s"), "layout_failed");
  EXPECT_EQ(fallbackReasonKey(""), "other");
  EXPECT_EQ(fallbackReasonKey("something new"), "other");
}

TEST(GoalAnswer, ChoiceTakesTheChosenFrontiersColumns) {
  const GoalChoice c = goalChoice(answer(), RunMoment{12.0, 3.0, 55.0});
  EXPECT_DOUBLE_EQ(c.sim_time_s, 12.0);
  EXPECT_DOUBLE_EQ(c.explored_pct, 55.0);
  EXPECT_EQ(c.frontier_cells, 3);
  EXPECT_FLOAT_EQ(static_cast<float>(c.frontier_size_m), 3 * 0.05f);
  EXPECT_DOUBLE_EQ(c.gain, 5.0);
  EXPECT_DOUBLE_EQ(c.path_distance_m, 6.5);
  EXPECT_EQ(c.footprint_reachable, 0);
  // Without measured properties the straight distance is robot to goal.
  GoalAnswer bare = answer();
  bare.properties.clear();
  EXPECT_DOUBLE_EQ(goalChoice(bare, RunMoment{}).straight_distance_m, 5.0);
}

TEST(GoalAnswer, DecisionEntryListsFrontiersAndCropsTheMapAroundTheGoal) {
  GoalAnswer a = answer();
  a.properties.clear();  // as a frontiers-only answer: no properties measured
  AnswerFrontier dropped{9, {{1.0, 1.0}}, {1.0, 1.0}};
  AnswerProperties dp;
  dp.dropped_reason = "too_small";
  a.dropped_frontiers = {dropped};
  a.dropped_properties = {dp};
  GridMap grid(100, 100, 0.1, 0.0, 0.0, std::vector<int8_t>(100 * 100, 0));
  a.map = grid;
  const GoalRequestEntry e = goalRequestEntry(a, goalChoice(a, RunMoment{}), "sent");
  EXPECT_EQ(e.status, "GOAL");
  EXPECT_EQ(e.action, "sent");
  ASSERT_EQ(e.frontiers.size(), 3u);
  EXPECT_EQ(e.frontiers[1].properties.frontier_id, 7);  // no properties measured: id and size from the frontier
  EXPECT_EQ(e.frontiers[1].properties.cells, 3);
  EXPECT_DOUBLE_EQ(e.frontiers[1].gain, 5.0);
  EXPECT_EQ(e.frontiers[2].dropped_reason, "too_small");
  ASSERT_EQ(e.crop.size(), 41u);
  EXPECT_EQ(e.crop[20][20], 'G');  // the goal in the middle
  EXPECT_NE(e.crop[20 - 2].find('F'), std::string::npos);  // the chosen frontier 0.2 m above it
  // No crop without the map, or for an answer without a goal.
  GoalAnswer no_map = answer();
  EXPECT_TRUE(goalRequestEntry(no_map, GoalChoice(), "sent").crop.empty());
  a.status = AnswerStatus::kNoFrontiers;
  EXPECT_EQ(goalRequestEntry(a, GoalChoice(), "finished").status, "NO_FRONTIERS");
  EXPECT_TRUE(goalRequestEntry(a, GoalChoice(), "finished").crop.empty());
}
