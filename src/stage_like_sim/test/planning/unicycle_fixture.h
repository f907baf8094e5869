// A perfect differential-drive robot for closed-loop tests, integrated in fine steps so collisions
// between control steps are seen too.
#pragma once

#include <cmath>

#include "stage_like_sim/planning/costmap.h"
#include "stage_like_sim/planning/disc_footprint_check.h"
#include "stage_like_sim/planning/path_follower.h"

namespace fixtures {

struct UnicycleRobot {
  stage_like_sim::Pose2D pose;
  double min_clearance = 0.3;  // smallest centre-to-obstacle distance seen (looking up to 0.3 m)

  void apply(const stage_like_sim::planning::VelocityCommand& cmd, double dt,
             const stage_like_sim::planning::Costmap& world) {
    const int substeps = 20;
    for (int i = 0; i < substeps; ++i) {
      const double h = dt / substeps;
      pose.x += cmd.v * h * std::cos(pose.yaw + 0.5 * cmd.w * h);
      pose.y += cmd.v * h * std::sin(pose.yaw + 0.5 * cmd.w * h);
      pose.yaw = stage_like_sim::normalizeAngle(pose.yaw + cmd.w * h);
      min_clearance = std::min(min_clearance, stage_like_sim::planning::segmentClearance(
                                                  world, {pose.x, pose.y}, {pose.x, pose.y}, 0.3));
    }
  }
};

}  // namespace fixtures
