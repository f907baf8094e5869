#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "stage_like_sim/slam_evaluation/replay_report.h"

using namespace stage_like_sim;
using namespace stage_like_sim::slam_evaluation;

namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A truth track along x at 1 m/s from t = 0 to 10 (world frame).
std::vector<StampedPose> straightTrack() {
  std::vector<StampedPose> track;
  for (int i = 0; i <= 10; ++i) track.push_back({static_cast<double>(i), {1.0 * i, 5.0, 0.0}});
  return track;
}

}  // namespace

TEST(ReplayReport, KeyframesOutsideTheTruthAreLeftOutAndTruthGoesIntoTheMapFrame) {
  const Pose2D start{0.0, 5.0, 0.0};
  const FinalTrajectory f = matchKeyframes({-1.0, 2.5, 4.0, 11.0}, {{}, {2.5, 0.0, 0.0}, {4.0, 0.1, 0.0}},
                                           straightTrack(), inverse(start));
  ASSERT_EQ(f.stamps.size(), 2u);  // -1 before the truth, 11 has no pose (and is after it)
  EXPECT_DOUBLE_EQ(f.stamps[1], 4.0);
  EXPECT_NEAR(f.truth[0].x, 2.5, 1e-12);
  EXPECT_NEAR(f.truth[0].y, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(f.estimate[1].y, 0.1);
}

// The keys slam_replay's users read, in order, one per line; null for what cannot be measured.
TEST(ReplayReport, JsonKeysAndNullsWithoutTruth) {
  ReplayRun run;
  run.bag = "/tmp/x.bag";
  run.scans = 3;
  run.wall_s = 1.5;
  const std::string json = replayReportJson(run, slam::OccupancyGridData{}, nullptr, Pose2D{});
  EXPECT_EQ(json.rfind("{\"bag\": \"/tmp/x.bag\", \"scans\": 3, \"scans_without_odometry\": 0, \"processed\": 0, "
                       "\"matched\": 0, \"wall_s\": 1.5, \"front_end_ms_mean\": 0,\n \"pose_error_online\": {", 0),
            0u);
  EXPECT_TRUE(has(json, ",\n \"pose_error_final_trajectory\": null,\n \"final_trajectory_affine_fit\": null,\n "
                        "\"final_trajectory_rigid_fit\": null,\n \"odometry_error\": {\"samples\": 0"));
  EXPECT_FALSE(has(json, "loop_closure"));
  EXPECT_FALSE(has(json, "map_alignment"));
  EXPECT_EQ(json.substr(json.size() - 4), "0}}\n");
}

TEST(ReplayReport, FitsLoopCountersAndMapAlignmentWithTruth) {
  ReplayRun run;
  const std::vector<StampedPose> track = straightTrack();
  std::vector<double> stamps;
  std::vector<Pose2D> poses;
  for (int i = 0; i <= 10; ++i) {
    stamps.push_back(i);
    poses.push_back({1.0 * i, 0.02 * std::sin(i), 0.0});  // the map frame starts at (0, 5)
  }
  run.final_trajectory = matchKeyframes(stamps, poses, track, inverse(Pose2D{0.0, 5.0, 0.0}));
  run.loop = slam::LoopClosureStats{};
  run.loop->attempts = 7;
  run.keyframes = 11;
  GridMap truth(100, 100, 0.1, {-1.0, 0.0});
  for (int x = 0; x < 100; ++x) truth.set(x, 60, true);  // a wall along y = 6.0 .. 6.1
  slam::OccupancyGridData map;
  map.width = 10;
  map.height = 20;
  map.resolution = 0.1;
  map.data.assign(200, 0);
  for (int x = 0; x < 10; ++x) map.data[10 * map.width + x] = 100;  // map y = 1.05: world y = 6.05
  const std::string json = replayReportJson(run, map, &truth, Pose2D{0.0, 5.0, 0.0});
  EXPECT_TRUE(has(json, "\"pose_error_final_trajectory\": {\"samples\": 11, "));
  EXPECT_TRUE(has(json, "\"final_trajectory_affine_fit\": {\"scale_max\": "));
  EXPECT_TRUE(has(json, "\"final_trajectory_rigid_fit\": {\"x_m\": "));
  EXPECT_TRUE(has(json, ",\n \"loop_closure\": {\"keyframes\": 11, \"attempts\": 7, \"accepted\": 0, "));
  EXPECT_TRUE(has(json, ",\n \"map_alignment\": {\"occupied_cells\": 10, \"within_1_cell\": 1, \"within_2_cells\": 1}"));
  EXPECT_TRUE(has(json, ",\n \"map_alignment_after_rigid_fit\": {\"occupied_cells\": 10, "));
  EXPECT_EQ(json.substr(json.size() - 3), "}}\n");
}
