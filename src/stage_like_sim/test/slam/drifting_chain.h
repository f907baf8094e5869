// Test fixture shared by the pose graph gtests: laps of a 10 m x 6 m rectangle in 0.5 m steps, and
// a chain of odometry edges along them with white noise plus a systematic turn error per corner
// (a pure scale error would close every loop exactly, so it is not simulated), initial poses by
// dead reckoning as a front end would give them.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "stage_like_sim/slam/pose_graph.h"

namespace stage_like_sim {
namespace slam {
namespace testing {

inline std::vector<Pose2D> rectangleLaps(int laps) {
  std::vector<Pose2D> out{Pose2D{0.0, 0.0, 0.0}};
  const int sides[4] = {20, 12, 20, 12};
  for (int lap = 0; lap < laps; ++lap)
    for (int side = 0; side < 4; ++side) {
      for (int k = 0; k < sides[side]; ++k) out.push_back(compose(out.back(), Pose2D{0.5, 0.0, 0.0}));
      out.push_back(compose(out.back(), Pose2D{0.0, 0.0, M_PI / 2}));
    }
  return out;
}

struct DriftingChain {
  std::vector<Pose2D> truth;
  PoseGraph graph;
};

inline DriftingChain driftingChain(int laps, unsigned seed, double turn_error = 0.03) {
  DriftingChain p;
  p.truth = rectangleLaps(laps);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  MotionNoise motion;
  p.graph.addNode(p.truth[0]);
  for (std::size_t i = 1; i < p.truth.size(); ++i) {
    Pose2D z = between(p.truth[i - 1], p.truth[i]);
    z.x += 0.01 * noise(rng);
    z.y += 0.01 * noise(rng);
    z.yaw += (std::abs(z.yaw) > 0.1 ? turn_error : 0.0) + 0.002 * noise(rng);
    PoseGraphEdge e;
    e.from = static_cast<int>(i) - 1;
    e.to = static_cast<int>(i);
    e.measurement = z;
    e.information = motionInformation(z, motion);
    p.graph.addNode(compose(p.graph.poses().back(), z));
    p.graph.addEdge(e);
  }
  return p;
}

}  // namespace testing
}  // namespace slam
}  // namespace stage_like_sim
