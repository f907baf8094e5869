// Frontier properties (frontier_properties.h) and the decision log's map crop on hand-made grids.
#include <gtest/gtest.h>

#include "ascii_grid.h"
#include "partial_map/decision_log.h"
#include "partial_map/frontier_properties.h"

using namespace partial_map;

namespace {
std::vector<FrontierProperties> describe(const GridMap& g, const Cell& robot, const std::vector<Frontier>& fs) {
  const PathDistanceField d(g, robot, CostmapParams{});
  const FootprintReach reach(g, robot, 0.2);
  return describeFrontiers(g, robot, fs, d, reach, true, 10.0);
}
}  // namespace

// A one-cell hole in a mapped wall between two mapped rooms: its frontier borders one unknown cell,
// an enclosed pocket, and little is visible behind it.
TEST(FrontierProperties, SpeckInAMappedWallIsAOneCellPocket) {
  const std::vector<std::string> rows = {
      "###########",
      "#.........#",
      "#.........#",
      "#.........#",
      "#####?#####",
      "#.........#",
      "#.........#",
      "#.........#",
      "###########",
  };
  const GridMap g = asciiGrid(rows);
  const auto fs = detectFrontiers(g, at(rows, 5, 1), FrontierParams{1});
  ASSERT_EQ(fs.size(), 1u);  // the cell in front of the hole (the other room is not reachable)
  const auto ps = describe(g, at(rows, 5, 1), fs);
  for (const auto& p : ps) {
    EXPECT_EQ(p.cells, 1);
    EXPECT_NEAR(p.size_m, 0.1, 1e-9);
    EXPECT_EQ(p.unknown_cells, 1);
    EXPECT_EQ(p.unknown_pocket_cells, 1);
    EXPECT_NEAR(p.visible_unknown_m2, 0.01, 1e-9);
  }
}

// An opening into a large unknown area: the pocket count reaches the cap.
TEST(FrontierProperties, OpeningIntoTheUnknownReachesThePocketCap) {
  std::vector<std::string> rows = {"#######" + std::string(30, '?')};
  for (int k = 0; k < 30; ++k) rows.push_back("#......" + std::string(30, '?'));
  rows.push_back("#######" + std::string(30, '?'));
  const GridMap g = asciiGrid(rows);
  const auto fs = detectFrontiers(g, at(rows, 2, 15), FrontierParams{1});
  ASSERT_EQ(fs.size(), 1u);
  const auto ps = describe(g, at(rows, 2, 15), fs);
  EXPECT_EQ(ps[0].cells, 30);
  EXPECT_EQ(ps[0].unknown_pocket_cells, kPocketCap);
  EXPECT_TRUE(ps[0].footprint_reachable);
  EXPECT_GT(ps[0].visible_unknown_m2, 5.0);
}

// A 0.3 m gap (3 free cells) in a wall: the laser saw through it into the room beyond, whose far
// side is still unknown, but the robot's 0.2 m disc does not fit through.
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
    "#..............#",
    "#..............#",
    "#..............#",
    "################",
};

TEST(FrontierProperties, RobotDiscDoesNotFitThroughANarrowGap) {
  const GridMap g = asciiGrid(kGap);
  const Cell robot = at(kGap, 7, 2);
  const auto fs = detectFrontiers(g, robot, FrontierParams{1});
  ASSERT_FALSE(fs.empty());
  const auto ps = describe(g, robot, fs);
  for (const auto& p : ps) EXPECT_FALSE(p.footprint_reachable) << "frontier " << p.frontier_id;
  // Reachable for the 4-connected search of Algorithm 2 and for the path field (which crosses the
  // lethal band at a cost), so only the footprint test tells.
  for (const auto& p : ps) EXPECT_GT(p.path_distance_m, 0.0);
}

TEST(FrontierProperties, WideDoorwayIsReachable) {
  std::vector<std::string> rows = kGap;
  rows[8] = "####.......#####";  // 0.7 m
  const GridMap g = asciiGrid(rows);
  const Cell robot = at(rows, 7, 2);
  const auto fs = detectFrontiers(g, robot, FrontierParams{1});
  ASSERT_FALSE(fs.empty());
  for (const auto& p : describe(g, robot, fs)) EXPECT_TRUE(p.footprint_reachable) << "frontier " << p.frontier_id;
}

// Frontier cells against a wall are touched by the disc standing 0.2 m off it.
TEST(FrontierProperties, FrontierAlongAWallInTheRobotsRoomIsReachable) {
  const std::vector<std::string> rows = {
      "##????####",
      "#........#",
      "#........#",
      "#........#",
      "#........#",
      "##########",
  };
  const GridMap g = asciiGrid(rows);
  const Cell robot = at(rows, 5, 3);
  const auto fs = detectFrontiers(g, robot, FrontierParams{1});
  ASSERT_EQ(fs.size(), 1u);
  const auto ps = describe(g, robot, fs);
  EXPECT_TRUE(ps[0].footprint_reachable);
  EXPECT_EQ(ps[0].unknown_cells, 4);
}

TEST(FrontierProperties, PathLengthIsGeometricNotCostWeighted) {
  const std::vector<std::string> rows = {
      "############",
      "#..........?",
      "############",
  };
  const GridMap g = asciiGrid(rows);
  const Cell robot = at(rows, 1, 1);
  const auto fs = detectFrontiers(g, robot, FrontierParams{1});
  ASSERT_EQ(fs.size(), 1u);
  const PathDistanceField d(g, robot, CostmapParams{});
  EXPECT_NEAR(d.lengthTo(fs[0].candidate), 0.9, 1e-9);
  EXPECT_GT(d.distanceTo(fs[0].candidate), 0.9);  // the corridor is inside the lethal band
}

TEST(DecisionLog, CropMarksCellsAndClipsAtTheBorder) {
  const std::vector<std::string> rows = {
      "###",
      "#.?",
      "###",
  };
  const GridMap g = asciiGrid(rows);
  const auto crop = asciiCrop(g, at(rows, 1, 1), 2, {{at(rows, 1, 1), 'G'}});
  ASSERT_EQ(crop.size(), 5u);
  EXPECT_EQ(crop[0], "     ");
  EXPECT_EQ(crop[1], " ### ");
  EXPECT_EQ(crop[2], " #G? ");
  EXPECT_EQ(crop[3], " ### ");
}

TEST(DecisionLog, OneJsonObjectPerLine) {
  DecisionLog log;
  GoalRequestEntry e;
  e.status = "GOAL";
  e.action = "sent";
  LoggedFrontier f;
  f.properties.cells = 3;
  f.dropped_reason = "too_small";
  e.frontiers.push_back(f);
  log.add(e);
  FrontierCheckEntry c;
  c.action = "kept";
  log.add(c);
  ASSERT_EQ(log.lines().size(), 2u);
  EXPECT_EQ(log.lines()[0].rfind("{\"type\": \"goal_request\"", 0), 0u);
  EXPECT_NE(log.lines()[0].find("\"dropped\": \"too_small\""), std::string::npos);
  EXPECT_NE(log.lines()[1].find("\"goal_to_frontier_m\": null"), std::string::npos);
}
