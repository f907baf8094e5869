#include "stage_like_sim/slam/loop_detector.h"

#include "stage_like_sim/slam/observed_endpoints.h"

#include <cmath>

namespace stage_like_sim {
namespace slam {

LoopDetector::LoopDetector(const LoopDetectorParams& params, const MapParams& map)
    : params_(params), map_(map), updater_(map.beam), matcher_(params.matcher) {}

LoopDetection LoopDetector::detect(const std::vector<KeyframePtr>& keyframes, const std::vector<Pose2D>& poses,
                                   int query) {
  LoopDetection out;
  out.query = query;
  const int n = static_cast<int>(std::min(keyframes.size(), poses.size()));
  if (query < 0 || query >= n || !keyframes[query]) return out;
  const Pose2D& qp = poses[query];
  const double qpath = keyframes[query]->path;

  // The oldest visit within reach (in the current estimate): the drift relative to it is the
  // largest, more recent visits are usually consistent with the current pose already, and
  // successive attempts keep matching the same visit (which the verification relies on). The
  // anchor is that visit's keyframe nearest to the current estimate.
  const double r2 = params_.search_radius * params_.search_radius;
  auto dist2 = [&](int i) {
    return (poses[i].x - qp.x) * (poses[i].x - qp.x) + (poses[i].y - qp.y) * (poses[i].y - qp.y);
  };
  int oldest = -1;
  for (int i = 0; i < query && oldest < 0; ++i) {
    if (!keyframes[i] || qpath - keyframes[i]->path < params_.min_path_gap) continue;
    if (dist2(i) <= r2) oldest = i;
  }
  if (oldest < 0) return out;
  double best_d2 = r2;
  for (int i = oldest; i < query; ++i) {
    if (!keyframes[i] || qpath - keyframes[i]->path < params_.min_path_gap) continue;
    if (keyframes[i]->path - keyframes[oldest]->path > params_.submap_path) break;
    if (dist2(i) <= best_d2) {
      best_d2 = dist2(i);
      out.anchor = i;
    }
  }
  if (out.anchor < 0) return out;
  out.candidate = true;

  // Submap: the old visit around the anchor.
  const Pose2D& ap = poses[out.anchor];
  const double apath = keyframes[out.anchor]->path;
  std::vector<int> submap;
  for (int i = 0; i < query; ++i) {
    if (!keyframes[i] || !keyframes[i]->scan || qpath - keyframes[i]->path < params_.min_path_gap) continue;
    if (std::abs(keyframes[i]->path - apath) > params_.submap_path) continue;
    if (std::hypot(poses[i].x - ap.x, poses[i].y - ap.y) > params_.submap_radius) continue;
    submap.push_back(i);
  }
  if (static_cast<int>(submap.size()) > params_.submap_max_keyframes && params_.submap_max_keyframes > 0) {
    std::vector<int> kept;
    const double step = static_cast<double>(submap.size()) / params_.submap_max_keyframes;
    for (int k = 0; k < params_.submap_max_keyframes; ++k) kept.push_back(submap[static_cast<std::size_t>(k * step)]);
    submap.swap(kept);
  }
  out.submap_keyframes = static_cast<int>(submap.size());
  RenderedMap target(map_);
  renderKeyframes(keyframes, poses, submap, &updater_, &target);

  // Query: the last query_path metres of scans in the query keyframe's frame; only returns matter.
  std::vector<ScanPoint> points;
  for (int i = query; i >= 0; --i) {
    if (!keyframes[i] || qpath - keyframes[i]->path > params_.query_path) break;
    const Pose2D to_query = compose(between(qp, poses[i]), keyframes[i]->laser);
    for (const ScanPoint& p : keyframePoints(*keyframes[i])) {
      if (!p.hit) continue;
      const Point2D q = transformPoint(to_query, {p.x, p.y});
      ScanPoint s;
      s.x = q.x;
      s.y = q.y;
      points.push_back(s);
    }
    ++out.query_keyframes;
  }

  // The query's scans come from several laser poses: the beams are taken from the query pose.
  if (params_.match_observed_only)
    points = observedEndpoints(target.grid, target.surfels, qp, {0.0, 0.0}, points,
                               params_.matcher.linear_window + target.grid.resolution(),
                               params_.matcher.occupied_log_odds, params_.matcher.min_points);
  out.match = matcher_.match(target.grid, &target.surfels, points, qp);
  out.accepted = out.match.accepted && out.match.translation_constraint >= params_.min_translation_constraint;
  if (out.accepted) {
    out.pose = out.match.pose;
    out.measurement = between(ap, out.pose);
  }
  return out;
}

}  // namespace slam
}  // namespace stage_like_sim
