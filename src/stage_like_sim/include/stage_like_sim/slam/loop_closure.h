// One loop closure attempt, from a snapshot of the keyframes, their poses and the pose graph's
// edges, so it can run on a worker thread while the front end goes on: detect a loop
// (LoopDetector); if the correction it implies is significant, optimise the pose graph with the
// new loop constraint (PoseGraph, robust) and re-render the whole grid and its wall surfels from
// the keyframes at the optimised poses (renderKeyframes). GridSlam applies the result.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <vector>

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/keyframe.h"
#include "stage_like_sim/slam/loop_detector.h"
#include "stage_like_sim/slam/map_renderer.h"
#include "stage_like_sim/slam/pose_graph.h"

namespace stage_like_sim {
namespace slam {

// Wall seconds since t0 (the timings in the statistics).
inline double secondsSince(const std::chrono::steady_clock::time_point& t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct LoopClosureParams {
  bool enabled = false;            // GridSlam keeps keyframes and closes loops (the node's default is on)
  bool async = true;               // run attempts on a worker thread (false: inline, deterministic, for tests)
  double search_interval = 1.0;    // travel between two attempts [m]
  double max_duty = 0.3;           // async: the worker is idle at least 1 - max_duty of the wall time
  // async, >= 0: the result of an attempt started at a scan stamped s is swapped in at the first scan
  // stamped s + apply_after or later, waiting for the worker if needed, and max_duty is not applied:
  // which scans see the closure then depends on the scans alone, not on how fast the worker ran
  // (lockstep, doc/interfaces.md). < 0: as soon as the worker is done (wall time decides).
  double apply_after = -1.0;       // [s of scan time]
  double min_correction = 0.05;    // an accepted loop moving the pose less than this [m] ...
  double min_correction_yaw = 0.005;  // ... and this [rad] only adds its constraint (no re-render)
  // Verification: a significant correction is applied only when the next accepted attempt (within
  // verify_path of travel) implies the same correction of the map, within verify_xy / verify_yaw.
  // A slide along a corridor or a wrong room lands where the noise puts it, so two attempts
  // from different scans rarely agree; a real drift is the same for both.
  bool verify = true;
  double verify_xy = 0.05;         // [m]
  double verify_yaw = 0.01;        // [rad]
  double verify_path = 3.0;        // [m]
  double loop_sigma_xy = 0.05;     // standard deviation of a loop constraint [m]
  double loop_sigma_yaw = 0.01;    // [rad]
  MotionNoise chain_noise;         // consecutive keyframes (scan matching / odometry)
  // Scan thinning (keyframe.h): once a keyframe is thin_age metres of travel old, its scan is dropped
  // when an older keyframe that keeps its scan lies within thin_distance and thin_angle of it (the
  // same view, seen before); its pose stays in the graph. Memory then grows with the places seen,
  // not with the distance driven. thin_distance <= 0: every scan is kept.
  double thin_distance = 0.3;      // [m]
  double thin_angle = 0.5;         // [rad]
  double thin_age = 15.0;          // [m of travel]; at least loop_min_path_gap keeps queries and submaps whole
  // Once this many keyframes were thinned, those whose only edges are the chain and confirming loop
  // constraints leave the graph (pose_graph_compaction.h): the graph then grows with the places seen
  // and the closures that moved the map, not with the distance driven. 0: every node stays.
  int compact_batch = 200;
  LoopDetectorParams detector;
  PoseGraphOptions graph;
};

struct LoopJobInput {
  std::vector<KeyframePtr> keyframes;  // 0 .. query
  std::vector<Pose2D> poses;
  std::vector<PoseGraphEdge> edges;    // only between nodes 0 .. query
  int query = -1;
  bool has_pending = false;            // an earlier attempt's correction waiting for verification
  Pose2D pending_correction;           // ... as a map-frame transform (corrected = this (+) estimate)
};

struct LoopJobResult {
  LoopDetection detection;
  PoseGraphEdge edge;               // the loop constraint (valid when detection.accepted)
  bool edge_only = false;           // accepted with a correction below min_correction: add the edge only
  bool unverified = false;          // significant, but no earlier attempt agrees yet: kept as pending
  Pose2D correction;                // map-frame correction the match implies (matched (+) estimate^-1)
  bool optimised = false;           // the graph was optimised with the edge and the map re-rendered
  bool rejected_by_graph = false;   // the optimisation switched the new loop constraint off as an outlier
  bool cancelled = false;
  std::vector<Pose2D> poses;        // optimised poses of nodes 0 .. query
  std::vector<char> enabled;        // enabled flags of the input edges after the optimisation
  std::unique_ptr<RenderedMap> map; // the grid re-rendered at `poses`
  PoseGraphResult graph;
  double detect_seconds = 0.0;
  double optimise_seconds = 0.0;
  double render_seconds = 0.0;
};

LoopJobResult runLoopJob(const LoopJobInput& input, const LoopClosureParams& params, const MapParams& map,
                         const std::atomic<bool>* cancel = nullptr);

}  // namespace slam
}  // namespace stage_like_sim
