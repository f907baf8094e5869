// The frontier rules (frontier_rules.h) and the navigator's goal judgements (goal_monitor.h) on
// hand-made grids: a one-cell speck along a wall, the unknown inside a thick wall, a 0.3 m gap the
// robot cannot pass, a frontier flickering between two map updates, a goal making no progress.
#include <gtest/gtest.h>

#include <cmath>

#include "ascii_grid.h"
#include "partial_map/frontier_properties.h"
#include "partial_map/goal_monitor.h"
#include "partial_map/next_goal_selection.h"
#include "partial_map/strategies/nearest_frontier_strategy.h"

using namespace partial_map;

namespace {
// The defaults of launch profile:=default (config/profiles/default/exploration.yaml).
NextGoalParams withRules() {
  NextGoalParams p;
  p.frontier.min_size = 1;  // let Algorithm 2 keep every frontier, so the rules decide
  p.rules.min_size_m = 0.3;
  p.rules.drop_unreachable = true;
  p.rules.min_visible_unknown_m2 = 0.5;
  return p;
}
std::string reasonOf(const ExplorableFrontiers& set, std::size_t k) { return set.dropped.at(k).reason; }
}  // namespace

// A room whose south wall misses one cell: beyond it, the outer wall of the building, mapped from
// the other side. The free cell in front of the gap is a one-cell frontier.
const std::vector<std::string> kSpeck = {
    "############",
    "#..........#",
    "#..........#",
    "#..........#",
    "#..........#",
    "#..........#",
    "#####?######",
    "############",
};

TEST(FrontierRules, OneCellSpeckAlongAWallIsTooSmall) {
  const GridMap g = asciiGrid(kSpeck);
  const Cell robot = at(kSpeck, 5, 2);
  NextGoalParams p = withRules();
  const ExplorableFrontiers set = explorableFrontiers(g, robot, GoalBlacklist{}, p);
  EXPECT_TRUE(set.frontiers.empty());
  ASSERT_EQ(set.dropped.size(), 1u);
  EXPECT_EQ(reasonOf(set, 0), kDropTooSmall);
  EXPECT_EQ(set.dropped[0].properties.cells, 1);
  // Without the size rule the speck still leads nowhere: 0.01 m^2 visible behind it.
  p.rules.min_size_m = 0.0;
  const ExplorableFrontiers by_view = explorableFrontiers(g, robot, GoalBlacklist{}, p);
  ASSERT_EQ(by_view.dropped.size(), 1u);
  EXPECT_EQ(reasonOf(by_view, 0), kDropLittleUnknown);
  EXPECT_NEAR(by_view.dropped[0].properties.visible_unknown_m2, 0.01, 1e-9);
  // The thesis's rules (all off) keep it: a goal.
  p.rules = FrontierRules{};
  EXPECT_EQ(explorableFrontiers(g, robot, GoalBlacklist{}, p).frontiers.size(), 1u);
}

// What most of the tail of doc/measurements/2026-12-18-exploration-tail.md is: the unseen inside of a thick wall. Its
// frontier runs 0.5 m along the wall, long enough for every size rule, but only 5 unknown cells lie
// behind it, so it is explored as far as the laser can tell.
TEST(FrontierRules, UnseenInsideOfAThickWallIsLittleUnknown) {
  const std::vector<std::string> rows = {
      "############",
      "#..........#",
      "#..........#",
      "#..........#",
      "#..........#",
      "#..........#",
      "###?????####",
      "############",
  };
  const GridMap g = asciiGrid(rows);
  const ExplorableFrontiers set = explorableFrontiers(g, at(rows, 5, 2), GoalBlacklist{}, withRules());
  EXPECT_TRUE(set.frontiers.empty());
  ASSERT_EQ(set.dropped.size(), 1u);
  EXPECT_EQ(reasonOf(set, 0), kDropLittleUnknown);
  EXPECT_EQ(set.dropped[0].properties.cells, 5);
  EXPECT_LT(set.dropped[0].properties.visible_unknown_m2, 0.06);
}

// A 0.3 m gap (3 free cells) in a wall: the laser saw through it into the room beyond, whose far
// corners are still unknown, but the robot's 0.2 m disc does not fit through.
const std::vector<std::string> kGap = {
    "################",
    "#..............#",
    "#..............#",
    "#..............#",
    "#..............#",
    "#..............#",
    "#..............#",
    "#..............#",
    "######...#######",
    "#?????.....????#",
    "#???.........??#",
    "#??...........?#",
    "#??...........?#",
    "#??...........?#",
    "#??...........?#",
    "################",
};

TEST(FrontierRules, GapTheRobotCannotPassIsUnreachable) {
  const GridMap g = asciiGrid(kGap);
  const Cell robot = at(kGap, 7, 2);
  const ExplorableFrontiers set = explorableFrontiers(g, robot, GoalBlacklist{}, withRules());
  EXPECT_TRUE(set.frontiers.empty());
  ASSERT_FALSE(set.dropped.empty());
  for (std::size_t k = 0; k < set.dropped.size(); ++k)
    if (set.dropped[k].properties.cells >= 3) EXPECT_EQ(reasonOf(set, k), kDropUnreachable);
  // Nothing is left to explore: the goal request says NO_FRONTIERS, with the drops for the log.
  NearestFrontierStrategy nearest;
  const NextGoalResult r = selectNextGoal(g, robot, nearest, GoalBlacklist{}, withRules());
  EXPECT_EQ(r.status, GoalStatus::kNoFrontiers);
  EXPECT_EQ(r.dropped.size(), set.dropped.size());
  // A 0.7 m doorway instead, into a room open to the unknown beyond its far side: the disc passes
  // and the room's frontiers are goals.
  std::vector<std::string> door = kGap;
  door[8] = "####.......#####";
  door.back() = "#??...........?#";
  for (int k = 0; k < 10; ++k) door.push_back(std::string(16, '?'));
  const ExplorableFrontiers open = explorableFrontiers(asciiGrid(door), robot, GoalBlacklist{}, withRules());
  EXPECT_FALSE(open.frontiers.empty());
  for (const DroppedFrontier& d : open.dropped) EXPECT_NE(d.reason, kDropUnreachable);
}

// The robot stands in a passage the map shows 0.3 m wide, narrower than its 0.4 m disc (SLAM noise
// on both walls, or a tight door it drove through): from there the disc reaches nothing beyond the
// 0.3 m escape radius, so the footprint test would call every frontier unreachable and end the
// run (seen: an env08 run ended "no_frontiers" at 73 % explored). It waives itself there; from the
// room at the passage's west end, where the disc moves, the rule still drops the frontier behind it.
TEST(FrontierRules, RobotInAPassageNarrowerThanItsDiscKeepsTheFrontiers) {
  // A 1.5 m x 1.2 m room (columns 1-15), a 2.5 m passage three cells (0.3 m) wide (columns 16-40),
  // then free space opening into 2.3 m of unknown (columns 41-45 free, 46-68 unknown).
  std::vector<std::string> grid_rows(14, std::string(70, '#'));
  for (int r = 1; r <= 12; ++r) {
    for (int c = 1; c <= 15; ++c) grid_rows[r][c] = '.';
    for (int c = 41; c <= 45; ++c) grid_rows[r][c] = '.';
    for (int c = 46; c <= 68; ++c) grid_rows[r][c] = '?';
  }
  for (int r = 6; r <= 8; ++r)
    for (int c = 16; c <= 40; ++c) grid_rows[r][c] = '.';
  const GridMap g = asciiGrid(grid_rows);
  const Cell in_passage = at(grid_rows, 28, 7);
  const FootprintReach reach(g, in_passage, 0.2);
  EXPECT_TRUE(reach.confined());
  const ExplorableFrontiers set = explorableFrontiers(g, in_passage, GoalBlacklist{}, withRules());
  EXPECT_FALSE(set.frontiers.empty());
  for (const DroppedFrontier& d : set.dropped) EXPECT_NE(d.reason, kDropUnreachable);
  NearestFrontierStrategy nearest;
  EXPECT_EQ(selectNextGoal(g, in_passage, nearest, GoalBlacklist{}, withRules()).status, GoalStatus::kGoal);
  // From the room at the west end the disc moves (not confined) and the rule applies: the far frontier
  // is behind the 0.3 m passage, unreachable for the disc.
  const Cell in_room = at(grid_rows, 8, 7);
  EXPECT_FALSE(FootprintReach(g, in_room, 0.2).confined());
  const ExplorableFrontiers from_room = explorableFrontiers(g, in_room, GoalBlacklist{}, withRules());
  EXPECT_TRUE(from_room.frontiers.empty());
  bool unreachable = false;
  for (const DroppedFrontier& d : from_room.dropped) unreachable = unreachable || d.reason == kDropUnreachable;
  EXPECT_TRUE(unreachable);
}

// The check's cheaper field (reachability and clearance only) places the same candidates and keeps
// the same frontiers as a goal request.
TEST(FrontierRules, CheckWithoutPathLengthsKeepsTheSameFrontiers) {
  for (const auto* rows : {&kSpeck, &kGap}) {
    const GridMap g = asciiGrid(*rows);
    const Cell robot = at(*rows, 5, 2);
    NextGoalParams p = withRules();
    p.rules.min_size_m = 0.0;
    p.rules.min_visible_unknown_m2 = 0.0;
    p.rules.drop_unreachable = false;
    const ExplorableFrontiers full = explorableFrontiers(g, robot, GoalBlacklist{}, p, true);
    const ExplorableFrontiers check = explorableFrontiers(g, robot, GoalBlacklist{}, p, false);
    ASSERT_EQ(full.frontiers.size(), check.frontiers.size());
    for (std::size_t k = 0; k < full.frontiers.size(); ++k) EXPECT_EQ(full.frontiers[k].candidate, check.frontiers[k].candidate);
    for (int y = 0; y < g.height(); ++y)
      for (int x = 0; x < g.width(); ++x) {
        EXPECT_EQ(std::isfinite(full.distances->distanceTo({x, y})), std::isfinite(check.distances->distanceTo({x, y})));
        EXPECT_NEAR(full.distances->clearanceAt({x, y}), check.distances->clearanceAt({x, y}), 1e-12);
      }
  }
}

TEST(FrontierRules, OpeningIntoUnseenSpaceIsKept) {
  std::vector<std::string> rows = {"########" + std::string(30, '?')};
  for (int k = 0; k < 20; ++k) rows.push_back("#......." + std::string(30, '?'));
  rows.push_back("########" + std::string(30, '?'));
  const GridMap g = asciiGrid(rows);
  const ExplorableFrontiers set = explorableFrontiers(g, at(rows, 3, 10), GoalBlacklist{}, withRules());
  ASSERT_EQ(set.frontiers.size(), 1u);
  EXPECT_TRUE(set.dropped.empty());
  NearestFrontierStrategy nearest;
  const NextGoalResult r = selectNextGoal(g, at(rows, 3, 10), nearest, GoalBlacklist{}, withRules());
  EXPECT_EQ(r.status, GoalStatus::kGoal);
  ASSERT_EQ(r.properties.size(), 1u);
  EXPECT_GT(r.properties[0].visible_unknown_m2, 0.5);
}

// Two map updates: in the second, scan noise marks the frontier's unknown cells free for one
// update, so the goal's frontier is missing; in the third it is back.
TEST(GoalFrontierWatch, FlickerBetweenTwoMapUpdatesDoesNotPreempt) {
  const std::vector<std::string> with = {
      "##########",
      "#........?",
      "#........?",
      "#........?",
      "##########",
  };
  std::vector<std::string> without = with;
  for (int r = 1; r <= 3; ++r) without[r][9] = '#';
  const GridMap a = asciiGrid(with), b = asciiGrid(without);
  const Cell robot = at(with, 2, 2);
  const Point2 goal = a.cellCenter(at(with, 6, 2));  // set back 0.2 m from the frontier
  auto distance = [&](const GridMap& g) { return nearestFrontierCell(g, detectFrontiers(g, robot, FrontierParams{1}), goal); };
  EXPECT_NEAR(distance(a), 0.2, 1e-9);
  EXPECT_TRUE(std::isinf(distance(b)));

  GoalFrontierWatch watch(0.5, 2);
  watch.reset(0.2);
  EXPECT_FALSE(watch.gone(1, distance(a)));
  EXPECT_FALSE(watch.gone(2, distance(b)));  // missing once
  EXPECT_FALSE(watch.gone(2, distance(b)));  // the same map looked at again counts once
  EXPECT_FALSE(watch.gone(3, distance(a)));  // back: the goal stays
  EXPECT_FALSE(watch.gone(4, distance(b)));
  EXPECT_TRUE(watch.gone(5, distance(b)));   // missing in two maps in a row: gone

  GoalFrontierWatch thesis(0.5, 1);  // preempt at the first miss (profile:=thesis)
  thesis.reset(0.2);
  EXPECT_TRUE(thesis.gone(2, distance(b)));
}

TEST(GoalFrontierWatch, RadiusCoversAGoalSetBackFromItsFrontier) {
  GoalFrontierWatch watch(0.5, 1, 0.1);
  watch.reset(0.7);  // the clearance search put the goal 0.7 m from its frontier
  EXPECT_NEAR(watch.radius(), 0.8, 1e-12);
  EXPECT_FALSE(watch.gone(1, 0.7));
  EXPECT_TRUE(watch.gone(2, 0.9));
  watch.reset();
  EXPECT_NEAR(watch.radius(), 0.5, 1e-12);
  GoalFrontierWatch thesis(0.5, 1, -1.0);  // profile:=thesis: the same-goal radius alone
  thesis.reset(0.7);
  EXPECT_NEAR(thesis.radius(), 0.5, 1e-12);
  EXPECT_TRUE(thesis.gone(1, 0.7));
}

TEST(GoalProgressMonitor, GoalMakingNoProgressStalls) {
  GoalProgressMonitor m(30.0, 0.5);
  m.start(100.0, 12.0);
  for (double t = 100.0; t <= 130.0; t += 1.0) EXPECT_FALSE(m.stalled(t, 12.0 - 0.01 * (t - 100.0))) << t;
  EXPECT_TRUE(m.stalled(131.0, 11.7));  // 0.3 m in 31 s: less than 0.5 m
}

TEST(GoalProgressMonitor, FarGoalDrivenTowardsSteadilyNeverStalls) {
  // 95 m of path at 0.3 m/s: 317 s, well beyond the fixed 180 s goal timeout.
  GoalProgressMonitor m(30.0, 0.5);
  m.start(0.0, 95.0);
  for (double t = 0.0; t < 316.0; t += 1.0) ASSERT_FALSE(m.stalled(t, 95.0 - 0.3 * t)) << t;
}

TEST(GoalProgressMonitor, DetourThenProgressAndDisabled) {
  GoalProgressMonitor m(30.0, 0.5);
  m.start(0.0, 10.0);
  EXPECT_FALSE(m.stalled(20.0, 14.0));  // the path grew (a wall appeared): no progress yet
  EXPECT_FALSE(m.stalled(29.0, 9.4));   // below the best by 0.6 m: progress
  EXPECT_FALSE(m.stalled(58.0, 9.4));
  EXPECT_TRUE(m.stalled(60.0, 9.4));
  GoalProgressMonitor off(0.0);
  off.start(0.0, 10.0);
  EXPECT_FALSE(off.stalled(1e6, 10.0));
}

TEST(GoalProgressMonitor, RemainingAlongThePlanShrinksAsTheRobotFollowsIt) {
  // An L-shaped plan: 4 m east, then 3 m north.
  std::vector<Point2> plan;
  for (int k = 0; k <= 40; ++k) plan.push_back({0.1 * k, 0.0});
  for (int k = 1; k <= 30; ++k) plan.push_back({4.0, 0.1 * k});
  EXPECT_NEAR(remainingAlongPath(plan, {0.0, 0.0}), 7.0, 1e-9);
  EXPECT_NEAR(remainingAlongPath(plan, {2.0, 0.1}), 5.1, 1e-9);  // 0.1 m off the plan, 5 m along it
  EXPECT_NEAR(remainingAlongPath(plan, {4.0, 3.0}), 0.0, 1e-9);
  EXPECT_EQ(remainingAlongPath({}, {1.0, 1.0}), 0.0);
  // The same plan, never republished, with the robot driving along it: steady progress.
  GoalProgressMonitor m(30.0, 0.5);
  m.start(0.0, remainingAlongPath(plan, {0.0, 0.0}));
  for (int t = 0; t <= 60; ++t) {
    const double along = std::min(7.0, 0.1 * t);
    const Point2 robot = along <= 4.0 ? Point2{along, 0.0} : Point2{4.0, along - 4.0};
    ASSERT_FALSE(m.stalled(t, remainingAlongPath(plan, robot))) << t;
  }
}
