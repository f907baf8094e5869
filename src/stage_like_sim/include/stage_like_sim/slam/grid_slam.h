// The grid SLAM pipeline (the gmapping stand-in of thesis §5.2.1, with a single
// map hypothesis instead of a particle filter): for each scan that passes the
// motion gate, predict the robot pose from odometry and the last correction,
// correct it by scan-to-map matching (of the endpoints the map can explain, observed_endpoints.h),
// integrate the scan at the corrected pose,
// and update the map -> odom transform that carries the correction.
// With loop closure on, every integrated scan is also kept as a keyframe, a node of an SE(2) pose
// graph chained to the previous one (an old keyframe's scan is dropped when an older one saw the
// same view, and such a keyframe later leaves the graph, so memory follows the places seen, not
// the distance driven); every search_interval metres, if the estimate is near a place
// mapped long before, a worker thread matches the recent scans against a submap of that old
// place with a wide window, optimises the graph with the loop constraint and re-renders the grid
// from the keyframes at the optimised poses (loop_closure.h). The front end goes on meanwhile on
// the old grid; the next scan after the worker finishes swaps the grid in, moves the keyframes
// added meanwhile (and map -> odom) by the correction of the loop's last keyframe, and integrates
// them into the new grid.
// ROS-free: the node feeds it scans and odometry poses.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <future>
#include <memory>
#include <vector>

#include "stage_like_sim/slam/beam_update.h"
#include "stage_like_sim/slam/correlative_scan_matcher.h"
#include "stage_like_sim/slam/laser_scan.h"
#include "stage_like_sim/slam/keyframe.h"
#include "stage_like_sim/slam/log_odds_grid.h"
#include "stage_like_sim/slam/loop_closure.h"
#include "stage_like_sim/slam/motion_gate.h"
#include "stage_like_sim/slam/pose_graph.h"
#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/wall_surfels.h"

namespace stage_like_sim {
namespace slam {

struct GridSlamParams {
  double resolution = 0.1;       // [m/cell]
  double linear_update = 0.2;    // process a scan after this much travel [m]
  double angular_update = 0.2;   // ... or this much rotation [rad]
  double temporal_update = -1.0; // ... or this many seconds (<= 0: never)
  double max_usable_range = 0.0; // returns beyond this only clear space [m]; 0 = the sensor's range_max
  // Track with only the endpoints the map can explain (observed_endpoints.h): endpoints on walls
  // not mapped yet would pull each match back onto the mapped part and shorten the map.
  bool match_observed_only = true;
  float clamp_min = -2.0f;       // log-odds clamping (p = 0.12 .. 0.97)
  float clamp_max = 3.5f;
  BeamModel beam;
  ScanMatcherParams matcher;
  LoopClosureParams loop;
};

struct LoopClosureStats {
  long long attempts = 0;          // loop searches run (an old place was near)
  long long accepted = 0;          // ... whose match passed the tests
  long long applied = 0;           // ... that moved the graph: optimised, re-rendered, swapped in
  long long constraints_only = 0;  // ... that agreed with the map already (constraint added only)
  long long unverified = 0;        // ... significant but not (yet) confirmed by the next attempt
  long long rejected_by_graph = 0; // ... switched off as outliers by the optimisation
  long long disabled_edges = 0;    // earlier loop constraints switched off by later optimisations
  double detect_seconds = 0.0;     // worker wall time, totals and maxima
  double optimise_seconds = 0.0;
  double optimise_max = 0.0;
  double render_seconds = 0.0;
  double render_max = 0.0;
  double apply_max = 0.0;          // front-end stall to swap a result in (catching up included)
  double last_correction = 0.0;    // translation of the current pose by the last applied closure [m]
  long long thinned_scans = 0;     // keyframes whose scan was dropped as a repeat view (LoopClosureParams::thin_*)
  long long removed_keyframes = 0; // thinned keyframes taken out of the graph (LoopClosureParams::compact_batch)
  long long dropped_confirming = 0; // confirming loop constraints dropped with them
};

// One finished loop closure attempt, for the node's log.
struct LoopEvent {
  int query = -1, anchor = -1;
  bool accepted = false, ambiguous = false, rejected_by_graph = false, constraint_only = false, applied = false;
  bool unverified = false;
  double translation_constraint = 0.0;
  double score = 0.0, second_score = 0.0;
  int points = 0;
  Pose2D correction;           // matched pose of the query in its estimated pose's frame
  double moved = 0.0;          // how far the applied closure moved the newest keyframe [m]
  double seconds = 0.0, optimise_seconds = 0.0, render_seconds = 0.0;
};

struct SlamUpdate {
  bool processed = false;  // false: motion gate closed, nothing changed
  bool matched = false;    // scan matching was accepted (else the odometry prediction was kept)
  ScanMatch match;
  Pose2D prediction;       // odometry-based prediction of the robot pose in the map
  Pose2D pose;             // the robot pose used for integration (map frame)
  int cells_updated = 0;
  double seconds = 0.0;    // wall time spent on this scan (matching + integration)
};

class GridSlam {
 public:
  explicit GridSlam(const GridSlamParams& params = GridSlamParams());
  ~GridSlam();
  GridSlam(const GridSlam&) = delete;
  GridSlam& operator=(const GridSlam&) = delete;

  // Pose of the laser in the robot (base_link) frame.
  void setLaserPose(const Pose2D& base_to_laser) { laser_pose_ = base_to_laser; }
  const Pose2D& laserPose() const { return laser_pose_; }

  // odom: base_link in the odom frame at the scan's time; stamp [s].
  SlamUpdate addScan(const LaserScan2D& scan, const Pose2D& odom, double stamp);

  // The correction of odometry: map -> odom. Identity until the first correction,
  // because map and odom both start at the robot's start pose.
  const Pose2D& mapToOdom() const { return map_to_odom_; }
  // Robot pose in the map frame for an odometry pose.
  Pose2D robotPose(const Pose2D& odom) const { return compose(map_to_odom_, odom); }

  const LogOddsGrid& grid() const { return grid_; }
  // Changes whenever the map does, also when a loop closure swaps in a re-rendered grid.
  std::uint64_t mapVersion() const { return version_base_ + grid_.version(); }
  const WallSurfels& surfels() const { return surfels_; }
  const GridSlamParams& params() const { return params_; }

  // Statistics over the processed scans.
  long long processedScans() const { return processed_; }
  long long matchedScans() const { return matched_; }
  long long receivedScans() const { return received_; }
  double totalSeconds() const { return total_seconds_; }
  double maxSeconds() const { return max_seconds_; }

  // Loop closure state (empty when params.loop.enabled is false).
  const std::vector<KeyframePtr>& keyframes() const { return keyframes_; }
  const PoseGraph& graph() const { return graph_; }
  const LoopClosureStats& loopStats() const { return loop_stats_; }
  bool loopJobRunning() const { return job_.valid(); }
  // Blocks until a running loop closure attempt has finished and applies it (tests, shutdown).
  void waitForLoopClosure();
  // The attempts finished since the last call (at most 1000 are kept).
  std::vector<LoopEvent> takeLoopEvents();

 private:
  void storeKeyframe(const LaserScan2D& scan, const Pose2D& pose, double stamp);
  void thinOldKeyframes();
  void compactKeyframes();
  void maybeStartLoopJob(double stamp);
  void pollLoopJob(bool wait);
  void applyLoopResult(LoopJobResult* result);
  MapParams mapParams() const;

  GridSlamParams params_;
  LogOddsGrid grid_;
  WallSurfels surfels_;
  BeamUpdater updater_;
  CorrelativeScanMatcher matcher_;
  MotionGate gate_;
  Pose2D laser_pose_;
  Pose2D map_to_odom_;
  long long processed_ = 0;
  long long matched_ = 0;
  long long received_ = 0;
  double total_seconds_ = 0.0;
  double max_seconds_ = 0.0;
  std::uint64_t version_base_ = 0;

  std::vector<KeyframePtr> keyframes_;
  std::vector<int> scan_keepers_;    // thinning: keyframes before thin_next_ that kept their scan
  int thin_next_ = 0;                // thinning: the next keyframe to consider
  int thinned_since_compaction_ = 0;
  PoseGraph graph_;
  double path_ = 0.0;                // travel along the keyframes [m]
  double last_attempt_path_ = -1e9;
  std::future<LoopJobResult> job_;
  std::chrono::steady_clock::time_point job_start_, next_job_allowed_;
  double job_stamp_ = 0.0;           // scan stamp the running attempt started at
  std::atomic<bool> cancel_{false};
  LoopClosureStats loop_stats_;
  std::vector<LoopEvent> events_;
  bool has_pending_ = false;         // a correction waiting for verification (LoopClosureParams::verify)
  Pose2D pending_correction_;
  double pending_path_ = 0.0;
  double pending_anchor_path_ = 0.0;
};

}  // namespace slam
}  // namespace stage_like_sim
