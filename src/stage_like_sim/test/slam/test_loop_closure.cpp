#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <thread>
#include <vector>

#include "stage_like_sim/slam/grid_slam.h"
#include "stage_like_sim/slam/loop_closure.h"
#include "stage_like_sim/slam/loop_detector.h"
#include "stage_like_sim/slam/map_renderer.h"
#include "synthetic_world.h"

using namespace stage_like_sim;
using namespace stage_like_sim::slam;
using stage_like_sim::slam::testing::LaserConfig;
using stage_like_sim::slam::testing::makeOfficeWorld;
using stage_like_sim::slam::testing::SyntheticWorld;
using stage_like_sim::slam::testing::trajectory;

namespace {

// Out along the corridor to the east room, back through the west rooms, home: 50 m, the
// corridor and the start are seen again long (> 15 m of travel) after they were mapped.
const std::vector<std::pair<double, double>> kLoopTour = {
    {0, 0}, {9.5, 0}, {9.5, -3}, {9.5, 0}, {12.5, 0}, {12.5, 3}, {12.5, 0}, {2.5, 0}, {2.5, 3}, {2.5, 0},
    {2.5, -3}, {2.5, 0}, {0, 0}, {5, 0}};

// Keyframes of the tour every `spacing` metres (the scans from the true poses).
struct KeyframeSet {
  std::vector<KeyframePtr> keyframes;
  std::vector<Pose2D> truth;
};
KeyframeSet keyframesAlong(const SyntheticWorld& world, const std::vector<Pose2D>& path, double spacing) {
  KeyframeSet out;
  std::mt19937 rng(5);
  LaserConfig laser;
  double travelled = 0.0, since = 1e9;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      const double d = std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
      travelled += d;
      since += d + 0.2 * std::abs(normalizeAngle(path[i].yaw - path[i - 1].yaw));
    }
    if (since < spacing) continue;
    since = 0.0;
    auto kf = std::make_shared<Keyframe>();
    kf->scan = std::make_shared<const LaserScan2D>(world.scan(path[i], laser, &rng));
    kf->path = travelled;
    out.keyframes.push_back(kf);
    out.truth.push_back(path[i]);
  }
  return out;
}

// Cells and surfels of `slam`'s grid that differ from the keyframes re-rendered at the graph's poses.
int differingFromRerender(const GridSlam& slam, const GridSlamParams& params, int* known_out = nullptr) {
  MapParams mp;
  mp.resolution = params.resolution;
  mp.clamp_min = params.clamp_min;
  mp.clamp_max = params.clamp_max;
  mp.beam = params.beam;
  RenderedMap rendered(mp);
  BeamUpdater updater(mp.beam);
  std::vector<int> all(slam.keyframes().size());
  std::iota(all.begin(), all.end(), 0);
  renderKeyframes(slam.keyframes(), slam.graph().poses(), all, &updater, &rendered);
  const LogOddsGrid& a = slam.grid();
  const LogOddsGrid& b = rendered.grid;
  int differing = 0, known = 0;
  if (!(a.knownMin() == b.knownMin()) || !(a.knownMax() == b.knownMax())) ++differing;
  for (int y = a.knownMin().y; y <= a.knownMax().y; ++y)
    for (int x = a.knownMin().x; x <= a.knownMax().x; ++x) {
      const CellIndex c{x, y};
      known += a.known(c) ? 1 : 0;
      if (a.known(c) != b.known(c) || a.logOdds(c) != b.logOdds(c)) ++differing;
      Surfel sa, sb;
      const bool ha = slam.surfels().surfel(c, &sa), hb = rendered.surfels.surfel(c, &sb);
      if (ha != hb || (ha && (sa.mean_x != sb.mean_x || sa.mean_y != sb.mean_y || sa.normal_x != sb.normal_x ||
                              sa.hits != sb.hits)))
        ++differing;
    }
  if (slam.surfels().cells() != rendered.surfels.cells()) ++differing;
  if (known_out) *known_out = known;
  return differing;
}

struct DriveResult {
  std::vector<double> errors;
  double final_error = 0.0;
  double final_odom_error = 0.0;
  double aligned = 0.0;
  int differing_from_rerender = -1;
  LoopClosureStats stats;
};

// GridSlam along the tour with odometry that over-reports distance by 3 % and turns by 2 %,
// and a front end that never accepts a match (dead reckoning: what a long featureless corridor
// gives): only loop closure can correct the drift.
DriveResult drive(const SyntheticWorld& world, const std::vector<Pose2D>& truth, const GridSlamParams& params) {
  GridSlam slam(params);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  LaserConfig laser;
  Pose2D odom = truth.front();
  DriveResult out;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (i > 0) {
      Pose2D inc = between(truth[i - 1], truth[i]);
      inc.x = inc.x * 1.03 + 0.001 * noise(rng);
      inc.y = inc.y + 0.001 * noise(rng);
      inc.yaw = inc.yaw * 1.02 + 0.0005 * noise(rng);
      odom = compose(odom, inc);
    }
    slam.addScan(world.scan(truth[i], laser, &rng), odom, 0.1 * i);
    const Pose2D est = slam.robotPose(odom);
    out.errors.push_back(std::hypot(est.x - truth[i].x, est.y - truth[i].y));
  }
  slam.waitForLoopClosure();
  const Pose2D est = slam.robotPose(odom);
  out.final_error = std::hypot(est.x - truth.back().x, est.y - truth.back().y);
  out.final_odom_error = std::hypot(odom.x - truth.back().x, odom.y - truth.back().y);
  out.aligned = alignedFraction(slam.grid(), world);
  out.stats = slam.loopStats();
  if (params.loop.enabled) out.differing_from_rerender = differingFromRerender(slam, params);
  return out;
}

GridSlamParams deadReckoningParams(bool loop, bool async) {
  GridSlamParams p;
  p.matcher.min_score = 2.0;  // never accepted: the front end keeps odometry
  p.loop.enabled = loop;
  p.loop.async = async;
  // Every scan kept, so the map can be compared cell for cell with the keyframes re-rendered
  // (GridSlamClosesLoopsWithScanThinning drives the same tour with thinning on).
  p.loop.thin_distance = 0.0;
  // Dead reckoning this bad changes the drift by more than the verification tolerance between two
  // attempts 1 m apart; verification has its own test (LoopJobAppliesOnlyVerifiedCorrections).
  p.loop.verify = false;
  return p;
}

}  // namespace

// With no correction, the map re-rendered from the stored keyframes at their poses is the
// map the front end built incrementally, cell for cell and surfel for surfel.
TEST(LoopClosure, RenderingStoredScansEqualsIncrementalIntegration) {
  const SyntheticWorld world = makeOfficeWorld();
  GridSlamParams params;
  params.loop.enabled = true;
  params.loop.async = false;
  params.loop.detector.min_path_gap = 1e9;  // no loop is ever tried
  params.loop.thin_distance = 0.0;          // every scan kept (thinning has its own tests)
  GridSlam slam(params);
  slam.setLaserPose(Pose2D{0.1, 0.02, 0.01});  // an off-centre laser must be replayed as such
  std::mt19937 rng(2);
  LaserConfig laser;
  const auto truth = trajectory(kLoopTour, 0.5, 0.8);
  for (std::size_t i = 0; i < truth.size(); ++i)
    slam.addScan(world.scan(compose(truth[i], slam.laserPose()), laser, &rng), truth[i], 0.1 * i);
  ASSERT_GT(slam.keyframes().size(), 100u);
  EXPECT_EQ(static_cast<long long>(slam.keyframes().size()), slam.processedScans());
  EXPECT_EQ(slam.loopStats().attempts, 0);

  int known = 0;
  EXPECT_EQ(differingFromRerender(slam, params, &known), 0);
  EXPECT_GT(known, 5000);
}

// The second visit's poses are off by 0.7 m and 0.06 rad (beyond the 0.3 m tracking window):
// the detector matches them against the first visit and recovers the true pose.
TEST(LoopClosure, DetectorRecoversDriftBeyondTheTrackingWindow) {
  const SyntheticWorld world = makeOfficeWorld();
  const KeyframeSet set = keyframesAlong(world, trajectory(kLoopTour, 0.5, 0.8), 0.3);
  const int n = static_cast<int>(set.keyframes.size());
  // Drift: the poses after 40 m of travel (the last visit to the west rooms and the way back
  // home) are rotated by 0.06 rad about (6, 0) and shifted; the keyframes 15 m of travel before
  // the query or older (the first pass along the corridor and the way back) are exact.
  const Pose2D drift = compose(Pose2D{6.0 + 0.5, 0.0 - 0.4, 0.06}, Pose2D{-6.0, 0.0, 0.0});
  std::vector<Pose2D> poses = set.truth;
  for (int i = 0; i < n; ++i)
    if (set.keyframes[i]->path > 40.0) poses[i] = compose(drift, set.truth[i]);
  const int query = n - 1;  // near the start again, 50 m later
  const double offset = std::hypot(poses[query].x - set.truth[query].x, poses[query].y - set.truth[query].y);
  ASSERT_GT(offset, 0.5);

  MapParams mp;
  LoopDetector detector(LoopDetectorParams(), mp);
  const LoopDetection d = detector.detect(set.keyframes, poses, query);
  ASSERT_TRUE(d.candidate);
  ASSERT_TRUE(d.accepted) << "score " << d.match.score << ", second " << d.match.second_score << ", points "
                          << d.match.points;
  EXPECT_LT(set.keyframes[d.anchor]->path, 40.0);
  EXPECT_GT(d.submap_keyframes, 5);
  EXPECT_GT(d.query_keyframes, 3);
  EXPECT_NEAR(d.pose.x, set.truth[query].x, 0.05);
  EXPECT_NEAR(d.pose.y, set.truth[query].y, 0.05);
  EXPECT_NEAR(normalizeAngle(d.pose.yaw - set.truth[query].yaw), 0.0, 0.01);
  // The constraint is the true relative pose of the two keyframes.
  const Pose2D expected = between(set.truth[d.anchor], set.truth[query]);
  EXPECT_NEAR(d.measurement.x, expected.x, 0.05);
  EXPECT_NEAR(d.measurement.y, expected.y, 0.05);

  // The tracking matcher (0.3 m window) cannot: its best pose stays far from the truth.
  LoopDetectorParams narrow;
  narrow.matcher = ScanMatcherParams();
  narrow.matcher.min_points = 150;
  LoopDetector tracking(narrow, mp);
  const LoopDetection t = tracking.detect(set.keyframes, poses, query);
  EXPECT_TRUE(!t.match.accepted ||
              std::hypot(t.match.pose.x - set.truth[query].x, t.match.pose.y - set.truth[query].y) > 0.2);
}

// A significant correction is held until a second attempt implies the same correction of the map.
TEST(LoopClosure, LoopJobAppliesOnlyVerifiedCorrections) {
  const SyntheticWorld world = makeOfficeWorld();
  const KeyframeSet set = keyframesAlong(world, trajectory(kLoopTour, 0.5, 0.8), 0.3);
  const int n = static_cast<int>(set.keyframes.size());
  const Pose2D drift = compose(Pose2D{6.0 + 0.5, 0.0 - 0.4, 0.06}, Pose2D{-6.0, 0.0, 0.0});
  LoopJobInput input;
  input.keyframes = set.keyframes;
  input.poses = set.truth;
  for (int i = 0; i < n; ++i)
    if (set.keyframes[i]->path > 40.0) input.poses[i] = compose(drift, set.truth[i]);
  MotionNoise noise;
  for (int i = 1; i < n; ++i) {
    PoseGraphEdge e;
    e.from = i - 1;
    e.to = i;
    e.measurement = between(input.poses[i - 1], input.poses[i]);
    e.information = motionInformation(e.measurement, noise);
    input.edges.push_back(e);
  }
  input.query = n - 1;
  LoopClosureParams params;
  MapParams mp;

  const LoopJobResult first = runLoopJob(input, params, mp);
  ASSERT_TRUE(first.detection.accepted);
  EXPECT_TRUE(first.unverified);
  EXPECT_FALSE(first.optimised);
  // The correction undoes the injected drift.
  const Pose2D undone = compose(first.correction, drift);
  EXPECT_LT(std::hypot(undone.x, undone.y), 0.05);
  EXPECT_LT(std::abs(undone.yaw), 0.01);

  // A second attempt (one keyframe earlier: other scans, same drift) confirms it.
  input.has_pending = true;
  input.pending_correction = first.correction;
  LoopJobInput second_input = input;
  second_input.query = n - 4;
  second_input.keyframes.resize(n - 3);
  second_input.poses.resize(n - 3);
  second_input.edges.resize(n - 4);
  const LoopJobResult second = runLoopJob(second_input, params, mp);
  ASSERT_TRUE(second.detection.accepted);
  EXPECT_FALSE(second.unverified);
  ASSERT_TRUE(second.optimised);
  ASSERT_TRUE(second.map != nullptr);
  const Pose2D& fixed = second.poses[second_input.query];
  const Pose2D& truth = set.truth[second_input.query];
  EXPECT_LT(std::hypot(fixed.x - truth.x, fixed.y - truth.y), 0.05);
  EXPECT_LT(std::abs(normalizeAngle(fixed.yaw - truth.yaw)), 0.01);

  // A pending correction that disagrees (0.2 m off) does not confirm anything.
  input.pending_correction = compose(Pose2D{0.2, 0.0, 0.0}, first.correction);
  const LoopJobResult third = runLoopJob(input, params, mp);
  EXPECT_TRUE(third.unverified);
  EXPECT_FALSE(third.optimised);
}

// A long featureless corridor matches at any offset along it: the ambiguity check refuses it.
TEST(LoopClosure, DetectorRefusesAnAmbiguousCorridor) {
  SyntheticWorld corridor;
  corridor.addSegment(-5.0, -1.0, 60.0, -1.0);
  corridor.addSegment(-5.0, 1.0, 60.0, 1.0);
  // Out 40 m and back: the return passes the outbound poses.
  const KeyframeSet set = keyframesAlong(corridor, trajectory({{0, 0}, {40, 0}, {20, 0}}, 0.5, 0.8), 0.3);
  std::vector<Pose2D> poses = set.truth;
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (set.keyframes[i]->path > 40.5) poses[i].x += 0.8;  // drift along the corridor
  MapParams mp;
  LoopDetector detector(LoopDetectorParams(), mp);
  const LoopDetection d = detector.detect(set.keyframes, poses, static_cast<int>(poses.size()) - 1);
  ASSERT_TRUE(d.candidate);
  EXPECT_TRUE(d.match.ambiguous) << "score " << d.match.score << ", second " << d.match.second_score;
  EXPECT_FALSE(d.accepted);
}

// End to end: with only dead reckoning the pose and the map drift; with loop closure the
// drift is corrected each time the robot is back in a mapped place.
TEST(LoopClosure, GridSlamClosesLoopsAndCorrectsDrift) {
  const SyntheticWorld world = makeOfficeWorld();
  const auto truth = trajectory(kLoopTour, 0.5, 0.8);
  const DriveResult off = drive(world, truth, deadReckoningParams(false, false));
  const DriveResult on = drive(world, truth, deadReckoningParams(true, false));
  const double off_max = *std::max_element(off.errors.begin(), off.errors.end());
  const double off_mean = std::accumulate(off.errors.begin(), off.errors.end(), 0.0) / off.errors.size();
  const double on_mean = std::accumulate(on.errors.begin(), on.errors.end(), 0.0) / on.errors.size();
  EXPECT_GT(off_max, 0.6) << "the test needs drift beyond the tracking window";
  EXPECT_GE(on.stats.applied, 5);
  EXPECT_EQ(on.stats.rejected_by_graph, 0);
  EXPECT_LT(on_mean, 0.6 * off_mean);
  EXPECT_LT(on.final_error, 0.7 * off.final_error);
  EXPECT_GT(on.aligned, off.aligned + 0.1);
  // After every swap the map is exactly the keyframes rendered at the graph's poses.
  EXPECT_EQ(on.differing_from_rerender, 0);
  RecordProperty("mean_error_without_m", std::to_string(off_mean));
  RecordProperty("mean_error_with_m", std::to_string(on_mean));
  RecordProperty("final_error_without_m", std::to_string(off.final_error));
  RecordProperty("final_error_with_m", std::to_string(on.final_error));
  RecordProperty("closures_applied", std::to_string(on.stats.applied));
}

// Scan thinning on (the node's default): the second passes drop most of their scans, the drift
// is corrected as well as with every scan kept, and the map differs from the keyframes
// re-rendered only where a dropped scan had added to what the kept one saw.
TEST(LoopClosure, GridSlamClosesLoopsWithScanThinning) {
  const SyntheticWorld world = makeOfficeWorld();
  const auto truth = trajectory(kLoopTour, 0.5, 0.8);
  GridSlamParams all = deadReckoningParams(true, false);
  GridSlamParams thin = all;
  thin.loop.thin_distance = LoopClosureParams().thin_distance;
  const DriveResult kept = drive(world, truth, all);
  const DriveResult thinned = drive(world, truth, thin);
  EXPECT_EQ(kept.stats.thinned_scans, 0);
  EXPECT_GT(thinned.stats.thinned_scans, 20);
  EXPECT_GE(thinned.stats.applied, 5);
  const double kept_mean = std::accumulate(kept.errors.begin(), kept.errors.end(), 0.0) / kept.errors.size();
  const double thin_mean = std::accumulate(thinned.errors.begin(), thinned.errors.end(), 0.0) / thinned.errors.size();
  EXPECT_LT(thin_mean, 1.2 * kept_mean + 0.02);
  EXPECT_GT(thinned.aligned, kept.aligned - 0.05);
  RecordProperty("thinned_scans", std::to_string(thinned.stats.thinned_scans));
  RecordProperty("mean_error_all_scans_m", std::to_string(kept_mean));
  RecordProperty("mean_error_thinned_m", std::to_string(thin_mean));
}

// Thinning bounds the stored scans by the places seen: three laps of the same tour keep about
// as many scans as one lap has keyframes, the last thin_age metres keep every scan (loop queries
// and verification use them), and the thinned keyframes leave the graph in batches.
TEST(LoopClosure, ScanThinningKeepsOneScanPerView) {
  const SyntheticWorld world = makeOfficeWorld();
  GridSlamParams params;
  params.loop.enabled = true;
  params.loop.async = false;
  params.loop.detector.min_path_gap = 1e9;  // thinning alone
  GridSlam slam(params);
  std::mt19937 rng(4);
  LaserConfig laser;
  const auto lap = trajectory(kLoopTour, 0.5, 0.8);
  std::size_t lap_keyframes = 0;
  for (int l = 0; l < 3; ++l) {
    for (std::size_t i = 0; i < lap.size(); ++i)
      slam.addScan(world.scan(lap[i], laser, &rng), lap[i], 0.1 * (l * lap.size() + i));
    if (l == 0) lap_keyframes = slam.keyframes().size();
  }
  const auto& kfs = slam.keyframes();
  const LoopClosureStats& st = slam.loopStats();
  ASSERT_GT(lap_keyframes, 100u);
  EXPECT_EQ(static_cast<long long>(kfs.size()) + st.removed_keyframes, slam.processedScans());
  EXPECT_EQ(slam.graph().nodeCount(), static_cast<int>(kfs.size()));
  const long long with_scan = std::count_if(kfs.begin(), kfs.end(), [](const KeyframePtr& k) { return k->scan != nullptr; });
  EXPECT_EQ(with_scan + st.thinned_scans - st.removed_keyframes, static_cast<long long>(kfs.size()));
  EXPECT_LT(with_scan, static_cast<long long>(1.15 * lap_keyframes));
  EXPECT_GT(st.thinned_scans, static_cast<long long>(1.5 * lap_keyframes));
  // The thinned keyframes left the graph: it holds about one lap, not three.
  EXPECT_GT(st.removed_keyframes, static_cast<long long>(1.4 * lap_keyframes));
  EXPECT_LT(kfs.size(), static_cast<std::size_t>(1.3 * lap_keyframes));
  for (std::size_t i = 1; i < kfs.size(); ++i) EXPECT_LT(kfs[i - 1]->path, kfs[i]->path);
  RecordProperty("graph_nodes_after_three_laps", std::to_string(kfs.size()));
  const double newest = kfs.back()->path;
  for (const KeyframePtr& k : kfs)
    if (newest - k->path < params.loop.thin_age) EXPECT_TRUE(k->scan != nullptr) << "at " << k->path << " m";
  RecordProperty("lap_keyframes", std::to_string(lap_keyframes));
  RecordProperty("scans_kept_after_three_laps", std::to_string(with_scan));
}

// The same with the worker thread: results arrive some scans late (how many depends on the
// machine's load), the keyframes added meanwhile are carried by the correction and integrated
// into the swapped-in grid, so the map is again exactly the keyframes at the graph's poses.
TEST(LoopClosure, AsynchronousClosuresAreAppliedConsistently) {
  const SyntheticWorld world = makeOfficeWorld();
  const auto truth = trajectory(kLoopTour, 0.5, 0.8);
  GridSlamParams p = deadReckoningParams(true, true);
  p.loop.max_duty = 1.0;
  const DriveResult on = drive(world, truth, p);
  EXPECT_GE(on.stats.applied, 1);
  EXPECT_EQ(on.differing_from_rerender, 0);
}

// Lockstep (README "Lockstep"): with apply_after the worker still runs beside the front end, but
// each result is swapped in at the scan apply_after seconds after the one that started it, however
// fast the worker is; two runs, one beside a busy thread, give the same poses scan for scan.
TEST(LoopClosure, ApplyAfterMakesClosuresIndependentOfTheWorkersSpeed) {
  const SyntheticWorld world = makeOfficeWorld();
  const auto truth = trajectory(kLoopTour, 0.5, 0.8);
  GridSlamParams p = deadReckoningParams(true, true);
  p.loop.apply_after = 0.5;
  const DriveResult quiet = drive(world, truth, p);
  std::atomic<bool> stop{false};
  std::vector<std::thread> hogs;
  for (int i = 0; i < 1; ++i)
    hogs.emplace_back([&stop] {
      volatile double x = 0.0;
      while (!stop) x = x + 1.0;
    });
  const DriveResult busy = drive(world, truth, p);
  stop = true;
  for (auto& h : hogs) h.join();
  EXPECT_GE(quiet.stats.applied, 1);
  EXPECT_EQ(quiet.stats.applied, busy.stats.applied);
  EXPECT_EQ(quiet.stats.attempts, busy.stats.attempts);
  EXPECT_EQ(quiet.errors, busy.errors);
  EXPECT_EQ(busy.differing_from_rerender, 0);
}
