// Removing nodes from the keyframe chain of a pose graph: a node whose only edges are the chain
// edges to its neighbours (consecutive nodes, not robust) carries nothing but the path between
// them, so the two edges are replaced by their composition, with the covariance propagated to
// first order (Smith, Self & Cheeseman, "Estimating uncertain spatial relationships in robotics",
// 1990). Loop edges flagged `confirming` (they only agreed with the map) may be dropped with the
// node they end at. GridSlam uses it for keyframes whose scan was thinned (doc/grid_slam.md).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "stage_like_sim/slam/pose_graph.h"

namespace stage_like_sim {
namespace slam {

struct ChainCompaction {
  std::vector<int> old_to_new;  // -1 for a removed node
  int removed_nodes = 0;
  int dropped_confirming_edges = 0;
};

// The chain edge a (+) b with its information: the covariances of a and b propagated through the
// composition.
PoseGraphEdge composeChainEdges(const PoseGraphEdge& a, const PoseGraphEdge& b);

// Removes every node i with removable[i] != 0 that is neither the first nor the last node and
// whose edges are only: the chain edges i-1 -> i and i -> i+1, and loop edges with `confirming`
// set (dropped with it). Nodes kept keep their order; chain edges across removed nodes are merged.
ChainCompaction compactChain(PoseGraph* graph, const std::vector<char>& removable);

}  // namespace slam
}  // namespace stage_like_sim
