// layout_gain and layout_room_first (doc/exploration_node.md "Strategies") on a hand-made grid with a
// hand-made layout: the fake oracle answers what map_analyzer would (gains of the tied frontiers and
// the room polygons of explore_msgs/Room).
#include <gtest/gtest.h>

#include <cmath>

#include "ascii_grid.h"
#include "fake_layout_oracle.h"
#include "partial_map/next_goal_selection.h"
#include "partial_map/strategies/layout_gain_strategy.h"
#include "partial_map/strategies/layout_oracle.h"
#include "partial_map/strategies/strategy_factory.h"

using namespace partial_map;

namespace {

// Room A on the left (x < 1.05 m) with two gaps, a1 in its bottom wall and a2 in its top wall; a door
// into the long room B, which has a gap c in its bottom wall and is open at its far end b.
const std::vector<std::string> kRooms = {
    "#######???##############################",
    "#.........#...........................??",
    "#.........#...........................??",
    "#.....................................??",
    "#.........#...........................??",
    "#.........#...........................??",
    "##???###########???#####################",
};

LayoutRoom box(int id, double x0, double x1, bool partial, int frontier_id) {
  LayoutRoom r;
  r.id = id;
  r.polygon = {{x0, -0.5}, {x1, -0.5}, {x1, 1.2}, {x0, 1.2}};  // beyond the map: the predicted extension
  r.partial = partial;
  r.frontier_id = frontier_id;
  return r;
}

struct LayoutGainTest : ::testing::Test {
  GridMap grid = asciiGrid(kRooms);
  Cell robot = at(kRooms, 5, 3);  // inside room A
  NextGoalParams params;
  GoalBlacklist blacklist{0.5};
  StrategyParams sp;
  std::shared_ptr<FakeOracle> oracle = std::make_shared<FakeOracle>();
  int a1 = -1, a2 = -1, c = -1, b = -1;
  LayoutGainTest() {
    params.frontier.min_size = 2;
    sp.view.range = 1.0;  // each gap sees only its own unknown cells
    const auto probe = run("nearest");
    for (const auto& f : probe.frontiers) {
      const Point2 p = grid.cellCenter(f.cells.front());
      if (p.x > 3.7) b = f.id;
      else if (p.x > 1.2) c = f.id;
      else if (p.y < 0.3) a1 = f.id;
      else a2 = f.id;
    }
    oracle->calls = 0;
    oracle->answer.ok = true;
    oracle->answer.latency_s = 0.01;
  }
  NextGoalResult run(const std::string& name) {
    auto s = makeStrategy(name, sp, oracle);
    EXPECT_TRUE(s) << name;
    return selectNextGoal(grid, robot, *s, blacklist, params);
  }
  static const FrontierEvaluation& eval(const NextGoalResult& r, int id) {
    for (const auto& e : r.strategy.evaluations)
      if (e.frontier_id == id) return e;
    static FrontierEvaluation none;
    ADD_FAILURE() << "no evaluation of frontier " << id;
    return none;
  }
  // Room A partial and tied to a1, room B partial and tied to b (the frontier with most points in it).
  void twoPartialRooms(double area_a, double area_b) {
    oracle->answer.gains = {{a1, area_a}, {b, area_b}};
    oracle->answer.rooms = {box(0, -0.1, 1.05, true, a1), box(1, 1.05, 4.5, true, b)};
  }
};

}  // namespace

TEST_F(LayoutGainTest, TheGridHasTheFourGaps) {
  EXPECT_NE(a1, -1);
  EXPECT_NE(a2, -1);
  EXPECT_NE(c, -1);
  EXPECT_NE(b, -1);
  EXPECT_EQ(oracle->calls, 0);
}

TEST(LayoutRooms, PointInPolygonAndTheFrontiersOfARoom) {
  const std::vector<Point2> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};  // an L
  EXPECT_TRUE(pointInPolygon(l, {0.5, 1.5}));
  EXPECT_TRUE(pointInPolygon(l, {1.5, 0.5}));
  EXPECT_FALSE(pointInPolygon(l, {1.5, 1.5}));
  EXPECT_FALSE(pointInPolygon(l, {-0.1, 0.5}));
  const GridMap g = GridMap::filled(20, 20, 0.1, 0);
  Frontier inside{1, {{2, 2}, {3, 2}, {4, 2}}, {3, 2}};
  Frontier half{2, {{8, 2}, {9, 2}, {10, 2}, {11, 2}}, {10, 2}};  // two of four cells left of x = 1.0
  Frontier outside{3, {{15, 15}, {16, 15}, {17, 15}}, {16, 15}};
  Frontier tied{4, {{15, 18}, {16, 18}}, {16, 18}};  // tied by the analyzer wherever its cells lie
  LayoutRoom room;
  room.polygon = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  room.frontier_id = 4;
  const auto members = frontiersOfRoom(g, {inside, half, outside, tied}, room);
  EXPECT_EQ(members, (std::vector<std::size_t>{0, 1, 3}));
}

// Every reachable frontier is a candidate, with the nbv gain plus its room's predicted area: a small
// room tied to a1 does not hide the other gaps as F' does for `layout`.
TEST_F(LayoutGainTest, LayoutGainAddsTheRoomAreaToTheNbvGainOfEveryFrontier) {
  twoPartialRooms(0.01, 0.02);
  sp.alpha = 0.0;
  const auto nbv = run("nbv");
  const auto layout = run("layout");
  const auto r = run("layout_gain");
  ASSERT_EQ(r.status, GoalStatus::kGoal);
  EXPECT_FALSE(r.strategy.fallback) << r.strategy.fallback_reason;
  EXPECT_TRUE(r.strategy.layout_called);
  EXPECT_FALSE(r.strategy.early_stop);
  for (int id : {a1, a2, c, b}) EXPECT_TRUE(eval(r, id).evaluated) << id;
  EXPECT_FALSE(eval(layout, c).evaluated);
  EXPECT_NEAR(eval(r, a1).gain, eval(nbv, a1).gain + 0.01, 1e-9);
  EXPECT_NEAR(eval(r, b).gain, eval(nbv, b).gain + 0.02, 1e-9);
  // a2 lies in room A too, but the room's area goes to its one tied frontier only (counted once).
  EXPECT_DOUBLE_EQ(eval(r, a2).gain, eval(nbv, a2).gain);
  EXPECT_DOUBLE_EQ(eval(r, c).gain, eval(nbv, c).gain);
  // Gain only: the open end b sees most, with or without its room's small area.
  EXPECT_EQ(r.chosen_frontier_id, nbv.chosen_frontier_id);
  EXPECT_EQ(r.chosen_frontier_id, b);
  // A large predicted room behind a1 outweighs b's view.
  twoPartialRooms(50.0, 0.02);
  EXPECT_EQ(run("layout_gain").chosen_frontier_id, a1);
}

// With the weighted sum, a far room with a large area still wins for layout_gain (Eq. 4.1), while
// layout_room_first finishes room A, where the robot is, first.
TEST_F(LayoutGainTest, RoomFirstFinishesTheRobotsRoomBeforeAFarLargeRoom) {
  twoPartialRooms(0.5, 80.0);
  sp.alpha = 0.5;
  EXPECT_EQ(run("layout_gain").chosen_frontier_id, b);
  const auto r = run("layout_room_first");
  ASSERT_EQ(r.status, GoalStatus::kGoal);
  EXPECT_FALSE(r.strategy.fallback) << r.strategy.fallback_reason;
  EXPECT_TRUE(r.chosen_frontier_id == a1 || r.chosen_frontier_id == a2) << r.chosen_frontier_id;
  // Both gaps of room A are its frontiers (a2 by its cells inside the polygon); B's are not candidates.
  EXPECT_TRUE(eval(r, a1).evaluated);
  EXPECT_TRUE(eval(r, a2).evaluated);
  EXPECT_FALSE(eval(r, b).evaluated);
  EXPECT_FALSE(eval(r, c).evaluated);
  // Within the room only distance and view decide: the room's area is the same through either gap.
  EXPECT_DOUBLE_EQ(eval(r, a1).gain, eval(run("nbv"), a1).gain);
  // Room A finished (not partial any more): the next room is chosen as layout_gain would.
  oracle->answer.gains = {{b, 80.0}};
  oracle->answer.rooms = {box(0, -0.1, 1.05, false, -1), box(1, 1.05, 4.5, true, b)};
  const auto next = run("layout_room_first");
  EXPECT_EQ(next.chosen_frontier_id, b);
  for (int id : {a1, a2, c, b}) EXPECT_TRUE(eval(next, id).evaluated) << id;
  EXPECT_EQ(next.chosen_frontier_id, run("layout_gain").chosen_frontier_id);
}

// A robot in no room polygon (a doorway) goes on with the partial room whose frontier is nearest,
// however large a farther room is; without polygons the tied frontiers are the only known members.
TEST_F(LayoutGainTest, RoomFirstOutsideEveryRoomTakesTheNearestPartialRoom) {
  sp.alpha = 0.5;
  oracle->answer.gains = {{c, 0.5}, {b, 80.0}};
  oracle->answer.rooms = {box(1, 1.05, 2.6, true, c), box(2, 2.6, 4.5, true, b)};
  EXPECT_EQ(run("layout_gain").chosen_frontier_id, b);
  const auto r = run("layout_room_first");
  EXPECT_EQ(r.chosen_frontier_id, c);
  EXPECT_FALSE(eval(r, a1).evaluated);  // a1, a2 lie in no partial room
  EXPECT_FALSE(eval(r, b).evaluated);
  oracle->answer.rooms.clear();
  EXPECT_EQ(run("layout_room_first").chosen_frontier_id, c);
}

// The room's frontiers all unreachable (here: blacklisted): the robot leaves as layout_gain would.
TEST_F(LayoutGainTest, RoomFirstLeavesARoomWithNoReachableFrontier) {
  twoPartialRooms(0.5, 80.0);
  sp.alpha = 0.5;
  const auto probe = run("nearest");
  for (const auto& f : probe.frontiers)
    if (f.id == a1 || f.id == a2) blacklist.add(grid.cellCenter(f.candidate));
  const auto r = run("layout_room_first");
  ASSERT_EQ(r.status, GoalStatus::kGoal);
  EXPECT_FALSE(r.strategy.fallback);
  EXPECT_EQ(r.chosen_frontier_id, run("layout_gain").chosen_frontier_id);
}

// The fallbacks are `layout`'s: nbv scoring, with the reason.
TEST_F(LayoutGainTest, BothFallBackToNbvLikeLayout) {
  sp.alpha = 0.3;
  const auto nbv = run("nbv");
  for (const std::string name : {"layout_gain", "layout_room_first"}) {
    oracle->answer.ok = false;
    oracle->answer.error = "timed out after 5 s";
    auto r = run(name);
    ASSERT_EQ(r.status, GoalStatus::kGoal) << name;
    EXPECT_TRUE(r.strategy.fallback) << name;
    EXPECT_NE(r.strategy.fallback_reason.find("timed out"), std::string::npos) << name;
    EXPECT_EQ(r.chosen_frontier_id, nbv.chosen_frontier_id) << name;
    // No partial room: the nbv evaluations unchanged.
    oracle->answer.ok = true;
    oracle->answer.gains.clear();
    oracle->answer.rooms = {box(0, -0.1, 1.05, false, -1)};
    r = run(name);
    EXPECT_TRUE(r.strategy.fallback) << name;
    EXPECT_EQ(r.strategy.fallback_reason, "no reachable frontier tied to a partial room") << name;
    ASSERT_EQ(r.strategy.evaluations.size(), nbv.strategy.evaluations.size());
    for (std::size_t k = 0; k < r.strategy.evaluations.size(); ++k) {
      EXPECT_EQ(r.strategy.evaluations[k].evaluated, nbv.strategy.evaluations[k].evaluated);
      EXPECT_EQ(r.strategy.evaluations[k].gain, nbv.strategy.evaluations[k].gain);
      EXPECT_EQ(r.strategy.evaluations[k].utility, nbv.strategy.evaluations[k].utility);
    }
    auto no_oracle = makeStrategy(name, sp, nullptr);
    const auto alone = selectNextGoal(grid, robot, *no_oracle, blacklist, params);
    EXPECT_TRUE(alone.strategy.fallback);
    EXPECT_EQ(alone.strategy.fallback_reason, "no layout service configured");
    EXPECT_EQ(alone.chosen_frontier_id, nbv.chosen_frontier_id);
  }
}

// They report the §4.4 rule as `layout` does, and never act on it.
TEST_F(LayoutGainTest, NeitherStopsEarly) {
  twoPartialRooms(0.5, 0.5);
  oracle->answer.early_stop = true;
  for (const std::string name : {"layout_gain", "layout_room_first"}) {
    const auto r = run(name);
    EXPECT_EQ(r.status, GoalStatus::kGoal) << name;
    EXPECT_TRUE(r.strategy.layout_early_stop) << name;
    EXPECT_FALSE(r.strategy.early_stop) << name;
  }
}

// ~layout_scoring exp: the utility of every candidate is its gain (nbv visible area + its room's predicted
// area) times exp(-lambda * L), as nbv_exp scores the visible area alone; fallbacks stay nbv's.
TEST_F(LayoutGainTest, ExponentialScoringDiscountsTheGainWithTheDistance) {
  twoPartialRooms(2.0, 30.0);
  sp.layout_scoring = GainScoring::kExponential;
  sp.nbv_exp_lambda = 0.2;
  for (const std::string name : {"layout_gain", "layout_room_first"}) {
    const auto r = run(name);
    ASSERT_EQ(r.status, GoalStatus::kGoal) << name;
    EXPECT_FALSE(r.strategy.fallback) << r.strategy.fallback_reason;
    for (const auto& e : r.strategy.evaluations)
      if (e.evaluated) EXPECT_NEAR(e.utility, e.gain * std::exp(-0.2 * e.distance), 1e-9) << name << " " << e.frontier_id;
  }
  // layout_gain: b's 30 m^2 room, 9.9 m of path away, outweighs a1's 2 m^2 room 0.5 m away at lambda 0.2
  // (30.1 e^-1.99 = 4.1 against 2.06 e^-0.1 = 1.9) ...
  const auto far = run("layout_gain");
  EXPECT_EQ(far.chosen_frontier_id, b);
  EXPECT_NEAR(eval(far, b).gain, eval(run("nbv"), b).gain + 30.0, 1e-9);
  // ... not at lambda 3 (the distance dominates), and room-first stays in room A either way.
  sp.nbv_exp_lambda = 3.0;
  const auto near = run("layout_gain");
  EXPECT_TRUE(near.chosen_frontier_id == a1 || near.chosen_frontier_id == a2) << near.chosen_frontier_id;
  const auto first = run("layout_room_first");
  EXPECT_TRUE(first.chosen_frontier_id == a1 || first.chosen_frontier_id == a2) << first.chosen_frontier_id;
  // An oracle failure: the nbv fallback, scored as nbv.
  oracle->answer.ok = false;
  const auto fb = run("layout_gain");
  EXPECT_TRUE(fb.strategy.fallback);
  EXPECT_EQ(fb.chosen_frontier_id, run("nbv").chosen_frontier_id);
}
