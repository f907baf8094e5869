#include "stage_like_sim/slam/loop_closure.h"

#include <chrono>
#include <cmath>

namespace stage_like_sim {
namespace slam {

LoopJobResult runLoopJob(const LoopJobInput& input, const LoopClosureParams& params, const MapParams& map,
                         const std::atomic<bool>* cancel) {
  LoopJobResult out;
  auto t0 = std::chrono::steady_clock::now();
  LoopDetector detector(params.detector, map);
  out.detection = detector.detect(input.keyframes, input.poses, input.query);
  out.detect_seconds = secondsSince(t0);
  if (!out.detection.accepted) return out;

  const int q = input.query;
  out.edge.from = out.detection.anchor;
  out.edge.to = q;
  out.edge.measurement = out.detection.measurement;
  out.edge.information = Eigen::Matrix3d::Zero();
  out.edge.information(0, 0) = out.edge.information(1, 1) = 1.0 / (params.loop_sigma_xy * params.loop_sigma_xy);
  out.edge.information(2, 2) = 1.0 / (params.loop_sigma_yaw * params.loop_sigma_yaw);
  out.edge.robust = true;

  const Pose2D correction = between(input.poses[q], out.detection.pose);
  if (std::hypot(correction.x, correction.y) < params.min_correction &&
      std::abs(correction.yaw) < params.min_correction_yaw) {
    out.edge_only = true;  // the map already agrees: keep the constraint for later optimisations
    return out;
  }
  out.correction = compose(out.detection.pose, inverse(input.poses[q]));
  if (params.verify) {
    bool agrees = false;
    if (input.has_pending) {
      const Pose2D predicted = compose(input.pending_correction, input.poses[q]);
      agrees = std::hypot(predicted.x - out.detection.pose.x, predicted.y - out.detection.pose.y) <= params.verify_xy &&
               std::abs(normalizeAngle(predicted.yaw - out.detection.pose.yaw)) <= params.verify_yaw;
    }
    if (!agrees) {
      out.unverified = true;
      return out;
    }
  }

  t0 = std::chrono::steady_clock::now();
  PoseGraph graph;
  for (int i = 0; i <= q; ++i) graph.addNode(input.poses[i]);
  for (const PoseGraphEdge& e : input.edges) graph.addEdge(e);
  const int loop_index = graph.addEdge(out.edge);
  out.graph = graph.optimize(params.graph);
  out.optimise_seconds = secondsSince(t0);
  if (!graph.edges()[loop_index].enabled) {
    out.rejected_by_graph = true;
    return out;
  }
  out.poses = graph.poses();
  out.enabled.resize(input.edges.size());
  for (std::size_t i = 0; i < input.edges.size(); ++i) out.enabled[i] = graph.edges()[i].enabled ? 1 : 0;

  t0 = std::chrono::steady_clock::now();
  out.map.reset(new RenderedMap(map));
  BeamUpdater updater(map.beam);
  std::vector<int> all(static_cast<std::size_t>(q) + 1);
  for (int i = 0; i <= q; ++i) all[i] = i;
  if (!renderKeyframes(input.keyframes, out.poses, all, &updater, out.map.get(), cancel)) {
    out.cancelled = true;
    out.map.reset();
    return out;
  }
  out.render_seconds = secondsSince(t0);
  out.optimised = true;
  return out;
}

}  // namespace slam
}  // namespace stage_like_sim
