#include "stage_like_sim/slam/pose_graph_compaction.h"

#include <cmath>

#include <Eigen/LU>

namespace stage_like_sim {
namespace slam {

namespace {

bool isChainEdge(const PoseGraphEdge& e) { return !e.robust && e.to == e.from + 1; }

Eigen::Matrix3d covarianceOf(const Eigen::Matrix3d& information) { return information.inverse(); }

}  // namespace

PoseGraphEdge composeChainEdges(const PoseGraphEdge& a, const PoseGraphEdge& b) {
  PoseGraphEdge out;
  out.from = a.from;
  out.to = b.to;
  out.measurement = compose(a.measurement, b.measurement);
  out.enabled = a.enabled && b.enabled;
  // z = a (+) b: dz/da and dz/db at the measurements.
  const double c = std::cos(a.measurement.yaw), s = std::sin(a.measurement.yaw);
  const double bx = b.measurement.x, by = b.measurement.y;
  Eigen::Matrix3d ja = Eigen::Matrix3d::Identity();
  ja(0, 2) = -s * bx - c * by;
  ja(1, 2) = c * bx - s * by;
  Eigen::Matrix3d jb = Eigen::Matrix3d::Identity();
  jb(0, 0) = c;
  jb(0, 1) = -s;
  jb(1, 0) = s;
  jb(1, 1) = c;
  const Eigen::Matrix3d cov =
      ja * covarianceOf(a.information) * ja.transpose() + jb * covarianceOf(b.information) * jb.transpose();
  out.information = cov.inverse();
  out.information = 0.5 * (out.information + out.information.transpose());  // symmetric to rounding
  return out;
}

ChainCompaction compactChain(PoseGraph* graph, const std::vector<char>& removable) {
  ChainCompaction out;
  const int n = graph->nodeCount();
  std::vector<PoseGraphEdge>& edges = graph->edges();
  // Which nodes may go: marked, inner, no edge but its two chain edges and confirming loop edges.
  std::vector<char> go(n, 0);
  for (int i = 1; i + 1 < n; ++i) go[i] = i < static_cast<int>(removable.size()) && removable[i];
  std::vector<int> chain_in(n, -1), chain_out(n, -1);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const PoseGraphEdge& e = edges[k];
    if (isChainEdge(e)) {
      if (chain_out[e.from] < 0 && chain_in[e.to] < 0) {
        chain_out[e.from] = static_cast<int>(k);
        chain_in[e.to] = static_cast<int>(k);
        continue;
      }
    } else if (e.confirming) {
      continue;  // does not keep a node
    }
    go[e.from] = 0;
    go[e.to] = 0;
  }
  for (int i = 1; i + 1 < n; ++i)
    if (chain_in[i] < 0 || chain_out[i] < 0) go[i] = 0;  // the chain is broken here: nothing to merge

  out.old_to_new.assign(n, -1);
  std::vector<Pose2D> poses;
  poses.reserve(n);
  for (int i = 0; i < n; ++i) {
    if (go[i]) {
      ++out.removed_nodes;
      continue;
    }
    out.old_to_new[i] = static_cast<int>(poses.size());
    poses.push_back(graph->poses()[i]);
  }
  if (out.removed_nodes == 0) return out;

  std::vector<PoseGraphEdge> kept;
  kept.reserve(edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k) {
    PoseGraphEdge e = edges[k];
    if (isChainEdge(e) && chain_out[e.from] == static_cast<int>(k)) {
      if (go[e.from]) continue;  // merged into the edge that starts before the removed run
      int to = e.to;
      while (go[to]) {
        e = composeChainEdges(e, edges[chain_out[to]]);
        to = e.to;
      }
    } else if (go[e.from] || go[e.to]) {
      ++out.dropped_confirming_edges;  // only confirming loop edges reach a removed node
      continue;
    }
    e.from = out.old_to_new[e.from];
    e.to = out.old_to_new[e.to];
    kept.push_back(e);
  }
  PoseGraph compacted;
  for (const Pose2D& p : poses) compacted.addNode(p);
  for (const PoseGraphEdge& e : kept) compacted.addEdge(e);
  *graph = std::move(compacted);
  return out;
}

}  // namespace slam
}  // namespace stage_like_sim
