#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "stage_like_sim/slam/grid_slam.h"
#include "synthetic_world.h"

using namespace stage_like_sim;  // shared geometry (Pose2D, Point2D, normalizeAngle)
using namespace stage_like_sim::slam;
using stage_like_sim::slam::testing::LaserConfig;
using stage_like_sim::slam::testing::makeOfficeWorld;
using stage_like_sim::slam::testing::SyntheticWorld;
using stage_like_sim::slam::testing::trajectory;

namespace {
struct SlamRun {
  std::vector<double> slam_errors;
  double final_odom_error = 0.0;
  GridSlam slam;
  explicit SlamRun(const GridSlamParams& p) : slam(p) {}
};

// Runs SLAM along the trajectory with odometry that over-reports distance by 3 %
// and rotation by 4 %, plus white noise: a drift of metres over the run.
void drive(const SyntheticWorld& world, const std::vector<Pose2D>& truth, SlamRun* run) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  LaserConfig laser;
  Pose2D odom = truth.front();
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (i > 0) {
      Pose2D inc = between(truth[i - 1], truth[i]);
      inc.x = inc.x * 1.03 + 0.002 * noise(rng);
      inc.y = inc.y * 1.03 + 0.002 * noise(rng);
      inc.yaw = inc.yaw * 1.04 + 0.002 * noise(rng);
      odom = compose(odom, inc);
    }
    run->slam.addScan(world.scan(truth[i], laser, &rng), odom, 0.1 * i);
    const Pose2D est = run->slam.robotPose(odom);
    run->slam_errors.push_back(std::hypot(est.x - truth[i].x, est.y - truth[i].y));
  }
  run->final_odom_error = std::hypot(odom.x - truth.back().x, odom.y - truth.back().y);
}

const std::vector<std::pair<double, double>> kTour = {{0, 0},      {2.5, 0},  {2.5, 3},  {2.5, 0},
                                                      {9.5, 0},    {9.5, -3}, {9.5, 0},  {12.5, 0},
                                                      {12.5, 0.1}, {2.5, 0},  {2.5, -2.5}, {4.0, -2.5},
                                                      {2.5, -2.5}, {2.5, 0},  {0.5, 0}};
}  // namespace

// The map and the pose stay consistent with the ground truth while odometry drifts away.
TEST(GridSlam, CorrectsOdometryDriftAndBuildsAConsistentMap) {
  const SyntheticWorld world = makeOfficeWorld();
  const auto truth = trajectory(kTour, 0.5, 0.8);
  SlamRun run{GridSlamParams()};
  drive(world, truth, &run);

  const double mean = std::accumulate(run.slam_errors.begin(), run.slam_errors.end(), 0.0) / run.slam_errors.size();
  const double max = *std::max_element(run.slam_errors.begin(), run.slam_errors.end());
  EXPECT_GT(run.final_odom_error, 0.5) << "the test needs odometry that drifts";
  EXPECT_LT(run.slam_errors.back(), 0.05);
  EXPECT_LT(mean, 0.03);
  EXPECT_LT(max, 0.06);
  RecordProperty("mean_error_m", std::to_string(mean));
  RecordProperty("max_error_m", std::to_string(max));

  // >= 95 % of the occupied cells lie within one cell of a true wall.
  const LogOddsGrid& g = run.slam.grid();
  int occupied = 0;
  const double aligned = alignedFraction(g, world, &occupied);
  ASSERT_GT(occupied, 500);
  EXPECT_GE(aligned, 0.95) << occupied << " occupied cells";
  // The map grew past its first allocation to the whole 16 x 10 m building.
  EXPECT_GE((g.knownMax().x - g.knownMin().x + 1) * g.resolution(), 15.5);
  EXPECT_GE((g.knownMax().y - g.knownMin().y + 1) * g.resolution(), 9.5);
}

// linearUpdate / angularUpdate: a scan is processed only after enough motion, so a
// robot that stands still costs nothing, and the number of updates follows the path.
TEST(GridSlam, ProcessesScansOnlyAfterMotionThresholds) {
  const SyntheticWorld world = makeOfficeWorld();
  GridSlamParams params;
  params.linear_update = 0.5;
  params.angular_update = 0.5;
  GridSlam slam(params);
  LaserConfig laser;
  EXPECT_TRUE(slam.addScan(world.scan(Pose2D{}, laser, nullptr), Pose2D{}, 0.0).processed);
  for (int i = 1; i <= 50; ++i) EXPECT_FALSE(slam.addScan(world.scan(Pose2D{}, laser, nullptr), Pose2D{}, 0.1 * i).processed);
  // 0.1 m per scan along x: every fifth scan is processed.
  int processed = 0;
  for (int i = 1; i <= 40; ++i) {
    const Pose2D p{0.1 * i, 0.0, 0.0};
    if (slam.addScan(world.scan(p, laser, nullptr), p, 5.0 + 0.1 * i).processed) ++processed;
  }
  EXPECT_GE(processed, 6);
  EXPECT_LE(processed, 9);
  EXPECT_EQ(slam.receivedScans(), 91);
  EXPECT_EQ(slam.processedScans(), 1 + processed);
}

TEST(GridSlam, MapToOdomStartsAsIdentityAndCarriesTheCorrection) {
  const SyntheticWorld world = makeOfficeWorld();
  GridSlam slam;
  LaserConfig laser;
  slam.addScan(world.scan(Pose2D{}, laser, nullptr), Pose2D{}, 0.0);
  EXPECT_DOUBLE_EQ(slam.mapToOdom().x, 0.0);
  EXPECT_DOUBLE_EQ(slam.mapToOdom().yaw, 0.0);
  // The robot really moved 0.3 m, odometry says 0.45 m: the correction pulls it back.
  const Pose2D truth{0.3, 0.0, 0.0}, odom{0.45, 0.0, 0.0};
  const SlamUpdate u = slam.addScan(world.scan(truth, laser, nullptr), odom, 1.0);
  ASSERT_TRUE(u.processed);
  ASSERT_TRUE(u.matched);
  EXPECT_NEAR(slam.robotPose(odom).x, 0.3, 0.03);
  EXPECT_NEAR(slam.mapToOdom().x, -0.15, 0.03);
}

TEST(GridSlam, IgnoresEmptyAndInvalidScans) {
  GridSlam slam;
  LaserScan2D bad;
  bad.range_max = 10.0;
  bad.ranges = {std::nanf(""), -1.0f};
  EXPECT_FALSE(slam.addScan(bad, Pose2D{}, 0.0).processed);
  LaserScan2D empty;
  EXPECT_FALSE(slam.addScan(empty, Pose2D{}, 0.1).processed);
  EXPECT_FALSE(slam.grid().hasKnownCells());
}

namespace {
// Drives 40 m down a 2 m wide corridor with exact odometry; returns the final pose error. The walls
// are at y = -1 + offset and 1 + offset from the start, where the map's cells begin: offset 0 puts
// them on cell boundaries, 0.05 at cell centres.
Pose2D corridorDriveError(bool wall_fit_over_neighbours, unsigned seed, double offset = 0.0) {
  SyntheticWorld world;
  world.addSegment(-2.0, -1.0 + offset, 45.0, -1.0 + offset);
  world.addSegment(-2.0, 1.0 + offset, 45.0, 1.0 + offset);
  world.addSegment(-2.0, -1.0 + offset, -2.0, 1.0 + offset);
  GridSlamParams p;
  p.loop.enabled = false;
  p.matcher.wall_fit_over_neighbours = wall_fit_over_neighbours;
  GridSlam slam(p);
  std::mt19937 rng(seed);
  LaserConfig laser;
  Pose2D truth;
  for (int i = 0; truth.x < 40.0; ++i) {
    truth.x = 0.05 * i;
    slam.addScan(world.scan(truth, laser, &rng), truth, 0.1 * i);
  }
  const Pose2D est = slam.robotPose(truth);
  return Pose2D{est.x - truth.x, est.y - truth.y, normalizeAngle(est.yaw - truth.yaw)};
}
}  // namespace

// Each row of a wall split between two rows of cells has a surfel a little off the wall on its
// side; matched against those, the heading drifted by up to 0.0068 rad over 40 m (3 seeds) and bent
// the map (0.19 m across the corridor at its end). Fitting the wall over the neighbouring cells keeps
// it straight (0.0016 rad, 0.048 m). Along the corridor nothing constrains the pose, so only across and heading are tested.
TEST(GridSlam, CorridorAlongCellBoundariesStaysStraight) {
  double worst_yaw = 0.0, worst_y = 0.0, worst_yaw_per_cell = 0.0, worst_y_per_cell = 0.0, worst_yaw_centred = 0.0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Pose2D e = corridorDriveError(true, seed);
    worst_yaw = std::max(worst_yaw, std::abs(e.yaw));
    worst_y = std::max(worst_y, std::abs(e.y));
    const Pose2D per_cell = corridorDriveError(false, seed);
    worst_yaw_per_cell = std::max(worst_yaw_per_cell, std::abs(per_cell.yaw));
    worst_y_per_cell = std::max(worst_y_per_cell, std::abs(per_cell.y));
    worst_yaw_centred = std::max(worst_yaw_centred, std::abs(corridorDriveError(false, seed, 0.05).yaw));
  }
  EXPECT_LT(worst_yaw, 0.003);
  EXPECT_LT(worst_y, 0.08);
  RecordProperty("worst_yaw_error_rad", std::to_string(worst_yaw));
  RecordProperty("worst_cross_error_m", std::to_string(worst_y));
  RecordProperty("worst_yaw_error_per_cell_surfels_rad", std::to_string(worst_yaw_per_cell));
  RecordProperty("worst_cross_error_per_cell_surfels_m", std::to_string(worst_y_per_cell));
  RecordProperty("worst_yaw_error_per_cell_surfels_walls_at_cell_centres_rad", std::to_string(worst_yaw_centred));
}
