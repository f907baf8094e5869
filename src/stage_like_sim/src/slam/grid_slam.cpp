#include "stage_like_sim/slam/grid_slam.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "stage_like_sim/slam/observed_endpoints.h"
#include "stage_like_sim/slam/pose_graph_compaction.h"

namespace stage_like_sim {
namespace slam {

GridSlam::GridSlam(const GridSlamParams& params)
    : params_(params),
      grid_(params.resolution, params.clamp_min, params.clamp_max),
      surfels_(params.resolution),
      updater_(params.beam),
      matcher_(params.matcher),
      gate_(params.linear_update, params.angular_update, params.temporal_update) {}

GridSlam::~GridSlam() {
  cancel_ = true;  // a re-render in progress stops at its next scan
  if (job_.valid()) job_.wait();
}

MapParams GridSlam::mapParams() const {
  MapParams m;
  m.resolution = params_.resolution;
  m.clamp_min = params_.clamp_min;
  m.clamp_max = params_.clamp_max;
  m.beam = params_.beam;
  return m;
}

SlamUpdate GridSlam::addScan(const LaserScan2D& scan, const Pose2D& odom, double stamp) {
  SlamUpdate update;
  ++received_;
  // A finished closure is swapped in before this scan is used; with apply_after at a fixed scan.
  if (job_.valid()) {
    if (params_.loop.apply_after < 0) pollLoopJob(false);
    else if (stamp >= job_stamp_ + params_.loop.apply_after) pollLoopJob(true);
  }
  update.prediction = robotPose(odom);
  update.pose = update.prediction;
  if (!gate_.shouldProcess(odom, stamp)) return update;

  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<ScanPoint> points = scanToPoints(scan, params_.max_usable_range);
  if (points.empty()) return update;  // nothing usable: wait for the next scan, keep accumulating motion

  if (processed_ > 0) {
    // Endpoints in the robot frame, for matching the robot (not the laser) pose.
    std::vector<ScanPoint> in_base(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      in_base[i] = points[i];
      const Point2D b = transformPoint(laser_pose_, {points[i].x, points[i].y});
      in_base[i].x = b.x;
      in_base[i].y = b.y;
    }
    if (params_.match_observed_only)
      in_base = observedEndpoints(grid_, surfels_, update.prediction, {laser_pose_.x, laser_pose_.y}, in_base,
                                  params_.matcher.linear_window + params_.resolution,
                                  params_.matcher.occupied_log_odds, params_.matcher.min_points);
    update.match = matcher_.match(grid_, &surfels_, in_base, update.prediction);
    if (update.match.accepted) {
      update.matched = true;
      update.pose = update.match.pose;
      ++matched_;
    }
  }

  update.cells_updated = updater_.integrate(grid_, compose(update.pose, laser_pose_), points, &surfels_);
  map_to_odom_ = compose(update.pose, inverse(odom));
  gate_.markProcessed(stamp);
  update.processed = true;
  ++processed_;
  if (params_.loop.enabled) {
    storeKeyframe(scan, update.pose, stamp);
    maybeStartLoopJob(stamp);
  }

  update.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  total_seconds_ += update.seconds;
  max_seconds_ = std::max(max_seconds_, update.seconds);
  return update;
}

void GridSlam::storeKeyframe(const LaserScan2D& scan, const Pose2D& pose, double stamp) {
  auto kf = std::make_shared<Keyframe>();
  kf->scan = std::make_shared<const LaserScan2D>(scan);
  kf->laser = laser_pose_;
  kf->max_usable_range = params_.max_usable_range;
  const int n = graph_.nodeCount();
  if (n > 0) {
    // Chain edge: the front end's relative motion (scan matching, or odometry when rejected).
    const Pose2D& prev = graph_.poses()[n - 1];
    PoseGraphEdge e;
    e.from = n - 1;
    e.to = n;
    e.measurement = between(prev, pose);
    e.information = motionInformation(e.measurement, params_.loop.chain_noise);
    graph_.addEdge(e);
    path_ += std::hypot(pose.x - prev.x, pose.y - prev.y);
  }
  kf->path = path_;
  kf->stamp = stamp;
  graph_.addNode(pose);
  keyframes_.push_back(kf);
  thinOldKeyframes();
  // Indices change: only while no attempt holds a snapshot of them.
  if (params_.loop.compact_batch > 0 && thinned_since_compaction_ >= params_.loop.compact_batch && !job_.valid())
    compactKeyframes();
}

void GridSlam::compactKeyframes() {
  thinned_since_compaction_ = 0;
  std::vector<char> removable(keyframes_.size(), 0);
  for (std::size_t i = 0; i < keyframes_.size(); ++i) removable[i] = keyframes_[i]->scan ? 0 : 1;
  const ChainCompaction c = compactChain(&graph_, removable);
  if (c.removed_nodes == 0) return;
  std::vector<KeyframePtr> kept;
  kept.reserve(keyframes_.size() - c.removed_nodes);
  for (std::size_t i = 0; i < keyframes_.size(); ++i)
    if (c.old_to_new[i] >= 0) kept.push_back(keyframes_[i]);
  const int n = static_cast<int>(keyframes_.size());
  keyframes_.swap(kept);
  keyframes_.shrink_to_fit();
  for (int& j : scan_keepers_) j = c.old_to_new[j];  // they hold scans: never removed
  int next = static_cast<int>(keyframes_.size());
  for (int i = thin_next_; i < n; ++i)
    if (c.old_to_new[i] >= 0) {
      next = c.old_to_new[i];
      break;
    }
  thin_next_ = next;
  loop_stats_.removed_keyframes += c.removed_nodes;
  loop_stats_.dropped_confirming += c.dropped_confirming_edges;
}

void GridSlam::thinOldKeyframes() {
  const LoopClosureParams& lp = params_.loop;
  if (lp.thin_distance <= 0.0) return;
  const double d2 = lp.thin_distance * lp.thin_distance;
  const std::vector<Pose2D>& poses = graph_.poses();
  const int n = static_cast<int>(keyframes_.size());
  // Poses are read as they are now (after any closure), so "the same view" is judged in the corrected map.
  for (; thin_next_ < n && path_ - keyframes_[thin_next_]->path >= lp.thin_age; ++thin_next_) {
    const int k = thin_next_;
    if (!keyframes_[k]->scan) continue;
    const Pose2D& p = poses[k];
    bool seen = false;
    for (int j : scan_keepers_) {
      const Pose2D& q = poses[j];
      if ((q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y) <= d2 &&
          std::abs(normalizeAngle(q.yaw - p.yaw)) <= lp.thin_angle) {
        seen = true;
        break;
      }
    }
    if (!seen) {
      scan_keepers_.push_back(k);
      continue;
    }
    // A copy without the scan: a running loop attempt keeps its snapshot of the old one.
    auto thin = std::make_shared<Keyframe>(*keyframes_[k]);
    thin->scan.reset();
    keyframes_[k] = thin;
    ++loop_stats_.thinned_scans;
    ++thinned_since_compaction_;
  }
}

void GridSlam::maybeStartLoopJob(double stamp) {
  const LoopClosureParams& lp = params_.loop;
  if (job_.valid() || path_ - last_attempt_path_ < lp.search_interval) return;
  if (lp.async && lp.apply_after < 0 && std::chrono::steady_clock::now() < next_job_allowed_) return;
  last_attempt_path_ = path_;
  const int q = graph_.nodeCount() - 1;
  // Cheap pre-check on this thread (one pass over the poses): is any old keyframe near?
  const Pose2D& qp = graph_.poses()[q];
  const double r2 = lp.detector.search_radius * lp.detector.search_radius;
  bool near = false;
  for (int i = 0; i < q && !near; ++i) {
    if (path_ - keyframes_[i]->path < lp.detector.min_path_gap) break;  // paths only grow
    const Pose2D& p = graph_.poses()[i];
    near = (p.x - qp.x) * (p.x - qp.x) + (p.y - qp.y) * (p.y - qp.y) <= r2;
  }
  if (!near) return;

  ++loop_stats_.attempts;
  auto input = std::make_shared<LoopJobInput>();
  input->keyframes = keyframes_;
  input->poses = graph_.poses();
  input->edges = graph_.edges();
  input->query = q;
  if (has_pending_ && path_ - pending_path_ > lp.verify_path) has_pending_ = false;  // too old to confirm
  input->has_pending = has_pending_;
  input->pending_correction = pending_correction_;
  const MapParams map = mapParams();
  if (!lp.async) {
    LoopJobResult r = runLoopJob(*input, lp, map, &cancel_);
    applyLoopResult(&r);
    return;
  }
  job_start_ = std::chrono::steady_clock::now();
  job_stamp_ = stamp;
  const LoopClosureParams params = lp;
  const std::atomic<bool>* cancel = &cancel_;
  job_ = std::async(std::launch::async, [input, params, map, cancel]() {
    // Below the front end's priority (Linux: nice is per thread), so tracking keeps up.
    const int tid = static_cast<int>(syscall(SYS_gettid));
    errno = 0;
    const int nice_now = getpriority(PRIO_PROCESS, tid);
    if (errno == 0) setpriority(PRIO_PROCESS, tid, std::min(19, nice_now + 5));
    return runLoopJob(*input, params, map, cancel);
  });
}

void GridSlam::pollLoopJob(bool wait) {
  if (!job_.valid()) return;
  if (!wait && job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  LoopJobResult r = job_.get();
  const double busy = secondsSince(job_start_);
  const double duty = std::min(1.0, std::max(0.01, params_.loop.max_duty));
  next_job_allowed_ = std::chrono::steady_clock::now() +
                      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(busy * (1.0 / duty - 1.0)));
  applyLoopResult(&r);
}

void GridSlam::waitForLoopClosure() { pollLoopJob(true); }

void GridSlam::applyLoopResult(LoopJobResult* r) {
  LoopClosureStats& st = loop_stats_;
  LoopEvent ev;
  ev.query = r->detection.query;
  ev.anchor = r->detection.anchor;
  ev.accepted = r->detection.accepted;
  ev.ambiguous = r->detection.match.ambiguous;
  ev.score = r->detection.match.score;
  ev.second_score = r->detection.match.second_score;
  ev.points = r->detection.match.points;
  ev.rejected_by_graph = r->rejected_by_graph;
  ev.constraint_only = r->edge_only;
  ev.unverified = r->unverified;
  ev.translation_constraint = r->detection.match.translation_constraint;
  ev.seconds = r->detect_seconds + r->optimise_seconds + r->render_seconds;
  if (r->detection.accepted && r->detection.query < graph_.nodeCount())
    ev.correction = between(graph_.poses()[r->detection.query], r->detection.pose);
  ev.optimise_seconds = r->optimise_seconds;
  ev.render_seconds = r->render_seconds;
  if (events_.size() < 1000) events_.push_back(ev);
  st.detect_seconds += r->detect_seconds;
  st.optimise_seconds += r->optimise_seconds;
  st.optimise_max = std::max(st.optimise_max, r->optimise_seconds);
  st.render_seconds += r->render_seconds;
  st.render_max = std::max(st.render_max, r->render_seconds);
  if (!r->detection.accepted) return;
  ++st.accepted;
  if (r->rejected_by_graph) {
    ++st.rejected_by_graph;
    return;
  }
  // A held correction is about one old visit: a later significant match replaces it, but a match
  // that agrees with the map only drops it when it is on the same visit (the map may disagree
  // with other visits by other amounts: that is what is being fixed).
  const double anchor_path = keyframes_[r->detection.anchor]->path;
  const bool same_visit =
      has_pending_ && std::abs(anchor_path - pending_anchor_path_) <= params_.loop.detector.submap_path;
  if (r->unverified) {
    ++st.unverified;
    has_pending_ = true;
    pending_correction_ = r->correction;
    pending_path_ = keyframes_[r->detection.query]->path;
    pending_anchor_path_ = anchor_path;
    return;
  }
  if (same_visit) has_pending_ = false;
  if (r->edge_only) {
    ++st.constraints_only;
    r->edge.confirming = true;  // may leave with its node once that node's scan is thinned
    graph_.addEdge(r->edge);
    return;
  }
  if (!r->optimised || !r->map) return;  // cancelled
  has_pending_ = false;  // the poses move: a held correction no longer applies

  const auto t0 = std::chrono::steady_clock::now();
  const int q = r->detection.query;
  std::vector<Pose2D>& poses = graph_.poses();
  // The rigid correction of the loop's last keyframe carries the keyframes added since (they
  // hang off it by chain edges only) and the robot.
  const Pose2D delta = compose(r->poses[q], inverse(poses[q]));
  const Pose2D newest = poses.back();
  for (int i = 0; i <= q; ++i) poses[i] = r->poses[i];
  BeamUpdater updater(params_.beam);
  for (int i = q + 1; i < graph_.nodeCount(); ++i) {
    poses[i] = compose(delta, poses[i]);
    integrateKeyframe(*keyframes_[i], poses[i], &updater, &r->map->grid, &r->map->surfels);
  }
  for (std::size_t i = 0; i < r->enabled.size(); ++i) {
    PoseGraphEdge& e = graph_.edges()[i];
    if (e.enabled && !r->enabled[i]) ++st.disabled_edges;
    e.enabled = r->enabled[i] != 0;
  }
  graph_.addEdge(r->edge);
  const std::uint64_t old_version = mapVersion();
  grid_ = std::move(r->map->grid);
  surfels_ = std::move(r->map->surfels);
  version_base_ = old_version + 1 - grid_.version();  // modular: mapVersion() moves on
  map_to_odom_ = compose(delta, map_to_odom_);
  st.last_correction = std::hypot(poses.back().x - newest.x, poses.back().y - newest.y);
  ++st.applied;
  st.apply_max = std::max(st.apply_max, secondsSince(t0));
  events_.back().applied = true;
  events_.back().moved = st.last_correction;
}

std::vector<LoopEvent> GridSlam::takeLoopEvents() {
  std::vector<LoopEvent> out;
  out.swap(events_);
  return out;
}

}  // namespace slam
}  // namespace stage_like_sim
