#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "partial_map/exploration_metrics.h"
#include "partial_map/run_results.h"

#include <cstdlib>

using namespace partial_map;

TEST(ExploredAreaMeter, WorldCellsAreTransformedIntoTheMapFrame) {
  // Ground truth: 4x2 reachable cells of 1 m; the robot starts at (0.5, 0.5) facing +y.
  GridMap gt = GridMap::filled(4, 2, 1.0, 0);
  gt.set(3, 1, 100);  // an obstacle does not count
  ExploredAreaMeter meter(gt, {0.5, 0.5, M_PI / 2});
  EXPECT_EQ(meter.reachableCells(), 7u);
  GridMap map(10, 10, 1.0, -5.0, -5.0, std::vector<int8_t>(100, -1));
  EXPECT_DOUBLE_EQ(meter.exploredPct(map), 0.0);
  // World (1.5, 0.5) is 1 m ahead of the start along world +x, i.e. at map (0, -1).
  Cell c;
  ASSERT_TRUE(map.worldToCell(0.0 + 1e-6, -1.0 + 1e-6, &c));
  map.set(c.x, c.y, 0);
  EXPECT_NEAR(meter.exploredPct(map), 100.0 / 7.0, 1e-9);
  // Occupied counts as known too.
  ASSERT_TRUE(map.worldToCell(0.0 + 1e-6, 0.0 + 1e-6, &c));  // the start cell
  map.set(c.x, c.y, 100);
  EXPECT_NEAR(meter.exploredPct(map), 200.0 / 7.0, 1e-9);
  EXPECT_DOUBLE_EQ(meter.exploredPct(GridMap()), 0.0);
}

TEST(DistanceMeter, SumsSteps) {
  DistanceMeter d;
  d.update(0, 0);
  d.update(3, 4);
  d.update(3, 4.0000001);
  d.update(3, 5);
  EXPECT_NEAR(d.distance(), 6.0, 1e-6);
}

TEST(ExplorationRecord, TimeToPctAndLatencies) {
  ExplorationRecord r;
  r.addSample({0, 0, 10, 0, 0});
  r.addSample({10, 5, 91, 2, 0});
  r.addSample({20, 9, 96, 3, 1});
  EXPECT_DOUBLE_EQ(*r.timeToPct(90), 10.0);
  EXPECT_DOUBLE_EQ(*r.timeToPct(95), 20.0);
  EXPECT_FALSE(r.timeToPct(99).has_value());
  const auto s = latencyStats({0.3, 0.1, 0.2, 0.4});
  EXPECT_DOUBLE_EQ(*s.p50_ms, 200.0);
  EXPECT_DOUBLE_EQ(*s.p95_ms, 400.0);
  EXPECT_DOUBLE_EQ(*s.max_ms, 400.0);
  EXPECT_FALSE(latencyStats({}).p50_ms.has_value());
}

TEST(ExplorationRecord, FilesHaveTheSpecKeysAndColumns) {
  ExplorationRecord r;
  r.addSample({0, 0, 10, 0, 0});
  r.addSample({12.5, 3.25, 99.5, 4, 1});
  r.addLayoutLatency(0.25);
  RunSummary s;
  s.world = "small";
  s.strategy = "layout_es";
  s.termination = "early_stop";
  s.seed = 3;
  s.goals_selected = 4;
  s.goals_failed = 1;
  s.layout_calls = 1;
  const std::string json = summaryJson(s, r);
  for (const char* key : {"\"world\"", "\"strategy\"", "\"alpha\"", "\"seed\"", "\"termination\"", "\"sim_time_s\"",
                          "\"distance_m\"", "\"explored_pct\"", "\"goals_selected\"", "\"goals_failed\"",
                          "\"goal_failure_ratio\": 0.25", "\"time_to_pct\"", "\"90\": 12.5", "\"layout_calls\"",
                          "\"layout_latency_ms\"", "\"p50\": 250", "\"fallbacks\"", "\"wall_time_s\"",
                          "\"goals_repeated\": 0", "\"goals_preempted\": 0", "\"goals_succeeded\": 0",
                          "\"layout_early_stop_first\": null"})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  const std::string path = ::testing::TempDir() + "timeseries.csv";
  ASSERT_TRUE(r.writeTimeseriesCsv(path));
  std::ifstream f(path);
  std::string header, row;
  std::getline(f, header);
  EXPECT_EQ(header, "sim_time_s,distance_m,explored_pct,goals_selected,goals_failed");
  std::getline(f, row);
  std::getline(f, row);
  EXPECT_EQ(row, "12.500,3.250,99.5000,4,1");
  EXPECT_FALSE(r.writeTimeseriesCsv("/nonexistent-dir/x.csv"));
}

// doc/interfaces.md: goals_preempted / goals_succeeded count goals.csv's outcomes; layout_early_stop_first is
// the first request at which the layout's early-stop rule held (§4.4), null when it never did.
TEST(ExplorationRecord, GoalOutcomeCountsAndFirstLayoutEarlyStop) {
  ExplorationRecord r;
  r.addGoal({1, 0, 0, "succeeded"});
  r.addGoal({2, 1, 0, "preempted"});
  r.addGoal({3, 2, 0, "failed", "ABORTED: no path"});
  r.addGoal({4, 3, 0, "succeeded"});
  r.addGoal({5, 4, 0, "preempted"});
  r.addGoal({6, 5, 0, "preempted"});
  EXPECT_EQ(r.goalsWithOutcome("preempted"), 3u);
  EXPECT_EQ(r.goalsWithOutcome("succeeded"), 2u);
  EXPECT_EQ(r.goalsWithOutcome("failed"), 1u);
  RunSummary s;
  s.goals_selected = 6;
  s.goals_failed = 1;
  std::string json = summaryJson(s, r);
  EXPECT_NE(json.find("\"goals_preempted\": 3,\n"), std::string::npos) << json;
  EXPECT_NE(json.find("\"goals_succeeded\": 2,\n"), std::string::npos) << json;
  EXPECT_NE(json.find("\"layout_early_stop_first\": null,\n"), std::string::npos) << json;
  EXPECT_FALSE(r.layoutEarlyStopFirst().has_value());
  r.addLayoutEarlyStop({412.5, 96.25, 93.5});
  r.addLayoutEarlyStop({500.0, 120.0, 97.0});  // later ones are ignored
  ASSERT_TRUE(r.layoutEarlyStopFirst().has_value());
  EXPECT_DOUBLE_EQ(r.layoutEarlyStopFirst()->sim_time_s, 412.5);
  json = summaryJson(s, r);
  EXPECT_NE(json.find("\"layout_early_stop_first\": {\"sim_time_s\": 412.5, \"distance_m\": 96.25, "
                      "\"explored_pct\": 93.5},\n"),
            std::string::npos)
      << json;
  // The doc/interfaces.md keys are still there, in their order, before the extension keys.
  std::size_t last = 0;
  for (const char* key : {"\"world\"", "\"termination\"", "\"goals_failed\"", "\"fallbacks\"", "\"wall_time_s\"",
                          "\"goals_repeated\"", "\"goals_preempted\"", "\"goals_succeeded\"",
                          "\"layout_early_stop_first\"", "\"lockstep\"", "\"localization\"", "\"map_alignment\""}) {
    const std::size_t at = json.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    EXPECT_GT(at, last) << key;
    last = at;
  }
}

TEST(ExplorationRecord, LockstepIsNullWithoutItAndCountsDropsAndTimeoutsWithIt) {
  ExplorationRecord r;
  RunSummary s;
  EXPECT_NE(summaryJson(s, r).find("\"lockstep\": null,\n"), std::string::npos);
  s.lockstep = true;
  s.scans_dropped = 2;
  s.lockstep_timeouts = 1;
  EXPECT_NE(summaryJson(s, r).find("\"lockstep\": {\"scans_dropped\": 2, \"watchdog_timeouts\": 1},\n"),
            std::string::npos);
}

TEST(ExplorationRecord, LocalizationIsNullWithoutGroundTruthAndAnObjectWithIt) {
  ExplorationRecord r;
  RunSummary s;
  EXPECT_NE(summaryJson(s, r).find("\"localization\": null,\n  \"map_alignment\": null,\n"), std::string::npos);
  LocalizationErrorStats stats;
  stats.add({0, 0, 0}, {0.3, 0.4, 0});
  s.localization = stats.summary();
  const std::string json = summaryJson(s, r);
  EXPECT_NE(json.find("\"localization\": {\"samples\": 1, \"mean_error_m\": 0.5"), std::string::npos) << json;
  EXPECT_NE(json.find("\"max_error_m\": 0.5"), std::string::npos) << json;
  s.map_alignment = MapAlignment{200, 0.95, 0.99};
  EXPECT_NE(summaryJson(s, r).find("\"map_alignment\": {\"occupied_cells\": 200, \"within_1_cell\": 0.95, "
                                   "\"within_2_cells\": 0.99},\n"),
            std::string::npos);
}

// frontiers_dropped: the frontier rules' drops by reason (an empty object without any);
// return_to_start: null unless the navigator drove back, the last key.
TEST(ExplorationRecord, FrontiersDroppedByReason) {
  ExplorationRecord r;
  RunSummary s;
  EXPECT_NE(summaryJson(s, r).find("\"frontiers_dropped\": {},\n"), std::string::npos) << summaryJson(s, r);
  s.frontiers_dropped["little_unknown"] = 12;
  s.frontiers_dropped["too_small"] = 3;
  EXPECT_NE(summaryJson(s, r).find("\"frontiers_dropped\": {\"little_unknown\": 12, \"too_small\": 3},\n"),
            std::string::npos)
      << summaryJson(s, r);
  EXPECT_NE(summaryJson(s, r).find("\"return_to_start\": null\n}\n"), std::string::npos);
  s.return_to_start = ReturnToStart{true, 0.12, 420.5};
  EXPECT_NE(summaryJson(s, r).find("\"return_to_start\": {\"reached\": true, \"distance_m\": 0.12, \"sim_time_s\": 420.5}\n}\n"),
            std::string::npos)
      << summaryJson(s, r);
}

// fallbacks_by_reason: the fallbacks by reason key, beside the unchanged total (an empty object without any).
TEST(ExplorationRecord, FallbacksByReasonBesideTheTotal) {
  ExplorationRecord r;
  RunSummary s;
  EXPECT_NE(summaryJson(s, r).find("\"fallbacks_by_reason\": {},\n"), std::string::npos) << summaryJson(s, r);
  s.fallbacks = 5;
  s.fallbacks_by_reason["layout_timeout"] = 3;
  s.fallbacks_by_reason["no_partial_room"] = 2;
  const std::string json = summaryJson(s, r);
  EXPECT_NE(json.find("\"fallbacks\": 5,\n"), std::string::npos) << json;
  EXPECT_NE(json.find("\"fallbacks_by_reason\": {\"layout_timeout\": 3, \"no_partial_room\": 2},\n"), std::string::npos)
      << json;
}

TEST(ExplorationRecord, GoalsCsvQuotesTheFailureReason) {
  ExplorationRecord r;
  r.addGoal({1.5, 2, 3, "succeeded"});
  r.addGoal({4, -1, 0.5, "failed", "goal (-1.00, 0.50) is \"inside\" a known obstacle"});
  const std::string path = ::testing::TempDir() + "goals.csv";
  ASSERT_TRUE(writeGoalsCsv(path, r));
  std::ifstream f(path);
  std::string header, a, b;
  std::getline(f, header);
  std::getline(f, a);
  std::getline(f, b);
  // The SPEC columns first, in their order (users parse them); the choice columns after them.
  EXPECT_EQ(header.rfind("sim_time_s,x,y,outcome,reason,", 0), 0u) << header;
  EXPECT_EQ(a, "1.500,2.000,3.000,succeeded,,,,,,,,,,,,,");
  EXPECT_EQ(b, "4.000,-1.000,0.500,failed,\"goal (-1.00, 0.50) is \"\"inside\"\" a known obstacle\",,,,,,,,,,,,");
}

TEST(ExplorationRecord, GoalsCsvAppendsHowTheGoalWasChosen) {
  ExplorationRecord r;
  GoalChoice c;
  c.sim_time_s = 100.5;
  c.explored_pct = 99.25;
  c.frontier_cells = 4;
  c.frontier_size_m = 0.4;
  c.straight_distance_m = 12.0;
  c.path_distance_m = 15.5;
  c.gain = 0.0;  // a measured zero stays a zero; only unknown (-1) is left empty
  c.footprint_reachable = 0;
  r.addGoal({120, 1, 2, "preempted", "", c});
  const std::string path = ::testing::TempDir() + "goals_choice.csv";
  ASSERT_TRUE(writeGoalsCsv(path, r));
  std::ifstream f(path);
  std::string header, row;
  std::getline(f, header);
  std::getline(f, row);
  EXPECT_EQ(header, std::string(kGoalsCsvHeader));
  EXPECT_EQ(header,
            "sim_time_s,x,y,outcome,reason,chosen_sim_time_s,chosen_explored_pct,frontier_cells,frontier_size_m,"
            "straight_distance_m,path_distance_m,gain,unknown_cells,unknown_pocket_cells,frontier_clearance_m,"
            "footprint_reachable,visible_unknown_m2");
  EXPECT_EQ(row, "120.000,1.000,2.000,preempted,,100.500,99.2500,4,0.40,12.000,15.500,0.000,,,,0,");
}

namespace {
std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
}  // namespace

// Rows reach the disk as they are recorded (a killed navigator leaves them, doc/navigator.md), the
// same as the whole files written at the end, and none twice after those.
TEST(RunResultsAppender, AppendsRowsAsRecordedAndMatchesTheWholeFiles) {
  char tmpl[] = "/tmp/run_results_appender_XXXXXX";
  ASSERT_NE(mkdtemp(tmpl), nullptr);
  const std::string dir = std::string(tmpl) + "/episode";
  ExplorationRecord record;
  RunResultsAppender appender(dir);
  record.addSample({0.1, 0.0, 1.5, 0, 0});
  ASSERT_TRUE(appender.append(record));
  record.addSample({1.1, 0.4, 2.25, 1, 0});
  record.addGoal({1.1, 2.0, 3.0, "failed", "ABORTED: no path, really", std::nullopt});
  ASSERT_TRUE(appender.append(record));
  ASSERT_TRUE(appender.append(record));  // nothing new: nothing written
  const std::string ts = readFile(dir + "/timeseries.csv"), goals = readFile(dir + "/goals.csv");
  EXPECT_EQ(ts, "sim_time_s,distance_m,explored_pct,goals_selected,goals_failed\n0.100,0.000,1.5000,0,0\n"
                "1.100,0.400,2.2500,1,0\n");
  ASSERT_TRUE(record.writeTimeseriesCsv(dir + "/whole.csv"));
  EXPECT_EQ(readFile(dir + "/whole.csv"), ts);
  ASSERT_TRUE(writeGoalsCsv(dir + "/whole_goals.csv", record));
  EXPECT_EQ(readFile(dir + "/whole_goals.csv"), goals);
  appender.written(record);
  record.addSample({2.1, 0.8, 3.0, 1, 1});
  ASSERT_TRUE(appender.append(record));
  EXPECT_EQ(readFile(dir + "/timeseries.csv"), ts + "2.100,0.800,3.0000,1,1\n");
  std::system(("rm -rf " + std::string(tmpl)).c_str());
}
