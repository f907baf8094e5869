#include <gtest/gtest.h>

#include <cmath>

#include "ascii_grid.h"
#include "fake_layout_oracle.h"
#include "partial_map/next_goal_selection.h"
#include "partial_map/strategies/layout_oracle.h"
#include "partial_map/strategies/strategy_factory.h"

using namespace partial_map;

// A corridor with a small opening near the robot (left) and a wide unknown area far away (right).
const std::vector<std::string> kWorld = {
    "##############################",
    "#......................???????",
    "#......................???????",
    "#......................???????",
    "#......................???????",
    "##??##########################",
};

struct StrategiesTest : ::testing::Test {
  GridMap grid = asciiGrid(kWorld);
  Cell robot = at(kWorld, 2, 2);
  NextGoalParams params;
  GoalBlacklist blacklist{0.5};
  StrategyParams sp;
  std::shared_ptr<FakeOracle> oracle = std::make_shared<FakeOracle>();
  StrategiesTest() {
    params.frontier.min_size = 2;
    sp.view.range = 1.0;  // each opening sees only its own unknown area
  }
  NextGoalResult run(const std::string& name) {
    auto s = makeStrategy(name, sp, oracle);
    EXPECT_TRUE(s) << name;
    return selectNextGoal(grid, robot, *s, blacklist, params);
  }
  int frontierAtX(const NextGoalResult& r, bool right) {
    for (const auto& f : r.frontiers)
      if ((f.candidate.x > 15) == right) return f.id;
    return -1;
  }
};

TEST_F(StrategiesTest, FactoryKnowsEveryName) {
  for (const auto& n : strategyNames()) EXPECT_EQ(makeStrategy(n, sp, oracle)->name(), n);
  EXPECT_EQ(makeStrategy("bogus", sp, oracle), nullptr);
}

TEST_F(StrategiesTest, NearestPicksTheClosestFrontier) {
  const auto r = run("nearest");
  ASSERT_EQ(r.status, GoalStatus::kGoal);
  ASSERT_EQ(r.frontiers.size(), 2u);
  EXPECT_EQ(r.chosen_frontier_id, frontierAtX(r, false));
}

TEST_F(StrategiesTest, NbvAlphaTradesDistanceForGain) {
  sp.alpha = 0.0;  // gain only
  auto r = run("nbv");
  ASSERT_EQ(r.status, GoalStatus::kGoal);
  EXPECT_EQ(r.chosen_frontier_id, frontierAtX(r, true));
  for (const auto& e : r.strategy.evaluations) EXPECT_TRUE(e.evaluated);
  sp.alpha = 1.0;  // distance only
  r = run("nbv");
  EXPECT_EQ(r.chosen_frontier_id, frontierAtX(r, false));
  EXPECT_FALSE(r.strategy.fallback);
  EXPECT_EQ(oracle->calls, 0);
}

TEST_F(StrategiesTest, NbvExpDiscountsFarGain) {
  sp.nbv_exp_lambda = 0.0;  // pure area
  auto r = run("nbv_exp");
  EXPECT_EQ(r.chosen_frontier_id, frontierAtX(r, true));
  sp.nbv_exp_lambda = 50.0;  // distance dominates
  r = run("nbv_exp");
  EXPECT_EQ(r.chosen_frontier_id, frontierAtX(r, false));
}

TEST_F(StrategiesTest, LayoutEvaluatesOnlyTiedFrontiers) {
  const auto probe = run("nearest");
  const int left = frontierAtX(probe, false), right = frontierAtX(probe, true);
  oracle->answer.ok = true;
  oracle->answer.latency_s = 0.01;
  oracle->answer.gains = {{left, 4.0}};  // only the small opening is tied to a partial room
  sp.alpha = 0.0;
  const auto r = run("layout");
  ASSERT_EQ(r.status, GoalStatus::kGoal);
  EXPECT_EQ(r.chosen_frontier_id, left);
  EXPECT_FALSE(r.strategy.fallback);
  EXPECT_TRUE(r.strategy.layout_called);
  EXPECT_DOUBLE_EQ(r.strategy.evaluations[left].gain, 4.0);
  EXPECT_FALSE(r.strategy.evaluations[right].evaluated);
}

TEST_F(StrategiesTest, LayoutFallsBackToNbvOnErrorOrEmptyFPrime) {
  sp.alpha = 0.0;
  oracle->answer.ok = false;
  oracle->answer.error = "timed out after 5 s";
  auto r = run("layout");
  ASSERT_EQ(r.status, GoalStatus::kGoal);
  EXPECT_TRUE(r.strategy.fallback);
  EXPECT_NE(r.strategy.fallback_reason.find("timed out"), std::string::npos);
  EXPECT_EQ(r.chosen_frontier_id, frontierAtX(r, true));  // nbv gain, alpha 0
  oracle->answer.ok = true;
  oracle->answer.gains.clear();
  r = run("layout");
  EXPECT_TRUE(r.strategy.fallback);
  EXPECT_EQ(r.status, GoalStatus::kGoal);
  auto no_oracle = makeStrategy("layout", sp, nullptr);
  EXPECT_TRUE(selectNextGoal(grid, robot, *no_oracle, blacklist, params).strategy.fallback);
}

TEST_F(StrategiesTest, EarlyStopOnlyWithLayoutEs) {
  const auto probe = run("nearest");
  oracle->answer.ok = true;
  oracle->answer.early_stop = true;
  oracle->answer.gains = {{frontierAtX(probe, false), 0.5}};
  EXPECT_EQ(run("layout_es").status, GoalStatus::kEarlyStop);
  EXPECT_EQ(run("layout").status, GoalStatus::kGoal);
}

TEST_F(StrategiesTest, OpenFrontierGuardVetoesAVacuousEarlyStop) {
  const auto probe = run("nearest");
  const int right = frontierAtX(probe, true);
  const double right_length = probe.frontiers[right].cells.size() * grid.resolution();  // 4 cells, 0.4 m
  oracle->answer.ok = true;
  oracle->answer.early_stop = true;
  oracle->answer.gains = {{frontierAtX(probe, false), 0.5}};  // the wide opening is tied to no room
  sp.es_open_frontier_length = right_length - 0.05;
  const auto vetoed = run("layout_es");
  EXPECT_EQ(vetoed.status, GoalStatus::kGoal);
  EXPECT_FALSE(vetoed.strategy.early_stop);
  sp.es_open_frontier_length = right_length + 0.05;  // shorter than the guard: a small gap, stop
  EXPECT_EQ(run("layout_es").status, GoalStatus::kEarlyStop);
  sp.es_open_frontier_length = 0.0;  // doc/thesis_choices.md item 5 as written
  EXPECT_EQ(run("layout_es").status, GoalStatus::kEarlyStop);
  oracle->answer.gains[right] = 2.0;  // tied to a partial room: the analyzer's verdict stands
  sp.es_open_frontier_length = right_length - 0.05;
  EXPECT_EQ(run("layout_es").status, GoalStatus::kEarlyStop);
}

// nbv_es: the nbv goals whatever the layout says (here it ties only the small opening, which
// `layout` would choose with alpha 0); the layout is called on every request for the stop alone.
TEST_F(StrategiesTest, NbvEsChoosesTheNbvFrontier) {
  const auto probe = run("nearest");
  oracle->answer.ok = true;
  oracle->answer.latency_s = 0.01;
  oracle->answer.gains = {{frontierAtX(probe, false), 4.0}};
  for (double alpha : {0.0, 0.5, 1.0}) {
    sp.alpha = alpha;
    const auto nbv = run("nbv");
    const int calls = oracle->calls;
    const auto es = run("nbv_es");
    EXPECT_EQ(oracle->calls, calls + 1);
    ASSERT_EQ(es.status, GoalStatus::kGoal) << alpha;
    EXPECT_EQ(es.chosen_frontier_id, nbv.chosen_frontier_id) << alpha;
    EXPECT_EQ(es.goal.x, nbv.goal.x);
    EXPECT_EQ(es.goal.y, nbv.goal.y);
    ASSERT_EQ(es.strategy.evaluations.size(), nbv.strategy.evaluations.size());
    for (std::size_t k = 0; k < es.strategy.evaluations.size(); ++k) {
      EXPECT_EQ(es.strategy.evaluations[k].evaluated, nbv.strategy.evaluations[k].evaluated);
      EXPECT_EQ(es.strategy.evaluations[k].gain, nbv.strategy.evaluations[k].gain);
      EXPECT_EQ(es.strategy.evaluations[k].utility, nbv.strategy.evaluations[k].utility);
    }
    EXPECT_TRUE(es.strategy.layout_called);
    EXPECT_DOUBLE_EQ(es.strategy.layout_latency_s, 0.01);
    EXPECT_FALSE(es.strategy.fallback);
    EXPECT_FALSE(es.strategy.early_stop);
    EXPECT_FALSE(es.strategy.layout_early_stop);
  }
  sp.alpha = 0.0;
  EXPECT_EQ(run("nbv_es").chosen_frontier_id, frontierAtX(probe, true));
  EXPECT_EQ(run("layout").chosen_frontier_id, frontierAtX(probe, false));
}

// The same rule and open-frontier guard as layout_es (§4.4).
TEST_F(StrategiesTest, NbvEsStopsOnTheLayoutRuleUnlessTheGuardVetoes) {
  const auto probe = run("nearest");
  const int right = frontierAtX(probe, true);
  const double right_length = probe.frontiers[right].cells.size() * grid.resolution();
  oracle->answer.ok = true;
  oracle->answer.early_stop = true;
  oracle->answer.gains = {{frontierAtX(probe, false), 0.5}};  // the wide opening is tied to no room
  auto stopped = run("nbv_es");
  EXPECT_EQ(stopped.status, GoalStatus::kEarlyStop);
  EXPECT_TRUE(stopped.strategy.early_stop);
  EXPECT_TRUE(stopped.strategy.layout_early_stop);
  EXPECT_FALSE(stopped.strategy.fallback);
  sp.es_open_frontier_length = right_length + 0.05;  // the untied opening is shorter: a small gap, stop
  EXPECT_EQ(run("nbv_es").status, GoalStatus::kEarlyStop);
  sp.es_open_frontier_length = right_length - 0.05;  // a doorway the layout does not describe: go on
  const auto vetoed = run("nbv_es");
  EXPECT_EQ(vetoed.status, GoalStatus::kGoal);
  EXPECT_FALSE(vetoed.strategy.early_stop);
  EXPECT_FALSE(vetoed.strategy.layout_early_stop);
  EXPECT_EQ(vetoed.chosen_frontier_id, run("nbv").chosen_frontier_id);
  EXPECT_EQ(run("layout_es").status, GoalStatus::kGoal);  // layout_es agrees
  oracle->answer.early_stop = false;
  sp.es_open_frontier_length = 0.0;
  EXPECT_EQ(run("nbv_es").status, GoalStatus::kGoal);
}

TEST_F(StrategiesTest, NbvEsDoesNotStopWhenTheLayoutFails) {
  oracle->answer.ok = false;
  oracle->answer.early_stop = true;  // not to be trusted on an error
  oracle->answer.error = "service /map_analyzer/predict_layout is not up";
  oracle->answer.latency_s = 0.002;
  const auto r = run("nbv_es");
  ASSERT_EQ(r.status, GoalStatus::kGoal);
  EXPECT_FALSE(r.strategy.early_stop);
  EXPECT_FALSE(r.strategy.layout_early_stop);
  EXPECT_TRUE(r.strategy.fallback);  // counted in summary.json's fallbacks
  EXPECT_NE(r.strategy.fallback_reason.find("is not up"), std::string::npos) << r.strategy.fallback_reason;
  EXPECT_TRUE(r.strategy.layout_called);
  EXPECT_EQ(r.chosen_frontier_id, run("nbv").chosen_frontier_id);
  auto no_oracle = makeStrategy("nbv_es", sp, nullptr);
  const auto alone = selectNextGoal(grid, robot, *no_oracle, blacklist, params);
  EXPECT_EQ(alone.status, GoalStatus::kGoal);
  EXPECT_TRUE(alone.strategy.fallback);
  EXPECT_EQ(alone.strategy.fallback_reason, "no layout service configured");
  EXPECT_FALSE(alone.strategy.layout_called);
}

// `layout` reports the rule (with the same guard) without acting on it; layout_es acts on it.
TEST_F(StrategiesTest, LayoutReportsTheEarlyStopRuleWithoutStopping) {
  const auto probe = run("nearest");
  const int right = frontierAtX(probe, true);
  const double right_length = probe.frontiers[right].cells.size() * grid.resolution();
  oracle->answer.ok = true;
  oracle->answer.early_stop = true;
  oracle->answer.gains = {{frontierAtX(probe, false), 0.5}};
  const auto layout = run("layout");
  EXPECT_EQ(layout.status, GoalStatus::kGoal);
  EXPECT_FALSE(layout.strategy.early_stop);
  EXPECT_TRUE(layout.strategy.layout_early_stop);
  const auto es = run("layout_es");
  EXPECT_EQ(es.status, GoalStatus::kEarlyStop);
  EXPECT_TRUE(es.strategy.layout_early_stop);
  sp.es_open_frontier_length = right_length - 0.05;  // the guard vetoes the reported rule too
  EXPECT_FALSE(run("layout").strategy.layout_early_stop);
  sp.es_open_frontier_length = 0.0;
  oracle->answer.gains.clear();  // F' empty: the nbv-gain fallback, but the rule still holds
  const auto fallback = run("layout");
  EXPECT_TRUE(fallback.strategy.fallback);
  EXPECT_TRUE(fallback.strategy.layout_early_stop);
  oracle->answer.early_stop = false;
  EXPECT_FALSE(run("layout").strategy.layout_early_stop);
  oracle->answer.ok = false;
  oracle->answer.early_stop = true;
  EXPECT_FALSE(run("layout").strategy.layout_early_stop);
  EXPECT_FALSE(run("layout_es").strategy.layout_early_stop);
  EXPECT_EQ(run("layout_es").status, GoalStatus::kGoal);
}

// The navigator waits for map_analyzer exactly for the strategies that call it.
TEST_F(StrategiesTest, StrategyUsesLayoutIffItCallsTheOracle) {
  oracle->answer.ok = true;
  for (const auto& name : strategyNames()) {
    const int calls = oracle->calls;
    const auto r = run(name);
    EXPECT_EQ(oracle->calls > calls, strategyUsesLayout(name)) << name;
    if (!strategyUsesLayout(name)) EXPECT_FALSE(r.strategy.layout_early_stop) << name;
  }
  EXPECT_FALSE(strategyUsesLayout("bogus"));
}

TEST_F(StrategiesTest, NoFrontiersWhenEverythingIsKnown) {
  grid = GridMap::filled(10, 10, 0.1, 0);
  EXPECT_EQ(run("nbv").status, GoalStatus::kNoFrontiers);
  EXPECT_EQ(oracle->calls, 0);
}

TEST_F(StrategiesTest, ReachableFrontiersAreSelectNextGoalsFirstStep) {
  Cell start;
  std::string message;
  const auto frontiers = detectReachableFrontiers(grid, robot, blacklist, params, &start, &message);
  const auto full = run("layout");
  ASSERT_EQ(frontiers.size(), full.frontiers.size());
  for (std::size_t k = 0; k < frontiers.size(); ++k) EXPECT_EQ(frontiers[k].cells.size(), full.frontiers[k].cells.size());
  EXPECT_TRUE(message.empty());
  EXPECT_EQ(start.x, robot.x);
  // A blacklisted frontier is left out, and a robot on a wall cell starts from the nearest free cell.
  GoalBlacklist near_right{0.5};
  near_right.add(grid.cellCenter(full.frontiers[frontierAtX(full, true)].candidate));
  const Cell on_wall = at(kWorld, 2, 0);
  const auto rest = detectReachableFrontiers(grid, on_wall, near_right, params, &start, &message);
  EXPECT_EQ(rest.size(), frontiers.size() - 1);
  EXPECT_TRUE(grid.isFree(start));
  GridMap known = GridMap::filled(10, 10, 0.1, 0);
  EXPECT_TRUE(detectReachableFrontiers(known, {5, 5}, blacklist, params, &start, &message).empty());
  EXPECT_EQ(message, "no reachable frontier");
}

TEST(SelectBestLocation, ArgmaxOverEvaluatedOnly) {
  std::vector<FrontierEvaluation> e(3);
  e[0].utility = 0.2;
  e[0].evaluated = true;
  e[1].utility = 0.9;  // not evaluated: never chosen
  e[2].utility = 0.5;
  e[2].evaluated = true;
  EXPECT_EQ(selectBestLocation(e), 2);
  EXPECT_EQ(selectBestLocation({}), -1);
}

// Scoring the candidates on several threads gives exactly the single-threaded gains and utilities.
TEST(NbvThreads, SameEvaluationsOnAnyNumberOfThreads) {
  std::vector<std::string> rows;
  for (int y = 0; y < 60; ++y) {
    std::string r;
    for (int x = 0; x < 80; ++x) {
      const bool border = x == 0 || y == 0 || x == 79 || y == 59;
      const bool pillar = (x % 9 == 4 && y % 7 == 3);
      const bool unknown = ((x * 7 + y * 13) % 23 == 0) || (x > 60 && y % 11 < 4);
      r += border || pillar ? '#' : (unknown ? '?' : '.');
    }
    rows.push_back(r);
  }
  const GridMap grid = asciiGrid(rows);
  const Cell robot = at(rows, 2, 2);
  NextGoalParams params;
  params.frontier.min_size = 1;
  GoalBlacklist blacklist{0.5};
  StrategyParams sp;
  sp.view.range = 2.0;
  sp.view.num_threads = 1;
  auto one = makeStrategy("nbv", sp, nullptr);
  const auto a = selectNextGoal(grid, robot, *one, blacklist, params);
  ASSERT_GT(a.frontiers.size(), 10u);
  for (int threads : {2, 3, 64}) {
    sp.view.num_threads = threads;
    auto many = makeStrategy("nbv", sp, nullptr);
    const auto b = selectNextGoal(grid, robot, *many, blacklist, params);
    ASSERT_EQ(a.strategy.evaluations.size(), b.strategy.evaluations.size());
    for (std::size_t k = 0; k < a.strategy.evaluations.size(); ++k) {
      EXPECT_EQ(a.strategy.evaluations[k].gain, b.strategy.evaluations[k].gain) << threads << " threads, " << k;
      EXPECT_EQ(a.strategy.evaluations[k].utility, b.strategy.evaluations[k].utility) << threads << " threads, " << k;
    }
    EXPECT_EQ(a.chosen_frontier_id, b.chosen_frontier_id);
  }
}

// d of Eq. 4.1: the path length around a wall by default, the straight line (thesis §4.2.4) on request.
TEST(DistanceMetric, PathGoesAroundTheWallEuclideanDoesNot) {
  const std::vector<std::string> rows = {
      "?########",
      "?.......#",
      "#######.#",
      "#.......#",
      "#########",
  };
  const GridMap grid = asciiGrid(rows);
  const Cell robot = at(rows, 1, 3);
  auto nearest = makeStrategy("nearest", StrategyParams{}, nullptr);
  ASSERT_TRUE(nearest);
  NextGoalParams params;
  params.frontier.min_size = 1;
  params.costmap.robot_radius = 0.0;
  params.costmap.inflation_radius = 0.0;
  const GoalBlacklist none(0.5);

  const auto by_path = selectNextGoal(grid, robot, *nearest, none, params);
  ASSERT_EQ(by_path.status, GoalStatus::kGoal);
  ASSERT_EQ(by_path.strategy.evaluations.size(), 1u);
  EXPECT_GT(by_path.strategy.evaluations[0].distance, 1.2);  // around the wall: about 1.3-1.4 m

  params.distance_metric = DistanceMetric::kEuclidean;
  const auto straight = selectNextGoal(grid, robot, *nearest, none, params);
  ASSERT_EQ(straight.status, GoalStatus::kGoal);
  ASSERT_EQ(straight.strategy.evaluations.size(), 1u);
  const Point2 a = grid.cellCenter(robot), b = grid.cellCenter(straight.goal);
  EXPECT_NEAR(straight.strategy.evaluations[0].distance, std::hypot(b.x - a.x, b.y - a.y), 1e-9);
  EXPECT_LT(straight.strategy.evaluations[0].distance, 0.3);
  EXPECT_TRUE(straight.strategy.evaluations[0].evaluated);
}
