// move_base's rotate_recovery: before giving up on a goal for lack of progress, turn once on the
// spot. A disc robot can always turn in place, and the turn makes the SLAM integrate scans again
// (its update gate opens on rotation), which clears obstacles that were only in the map (drift,
// a scan seen at a grazing angle) and may have left the controller blocked.
#pragma once

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/planning/path_follower.h"

namespace stage_like_sim {
namespace planning {

class RotateRecovery {
 public:
  explicit RotateRecovery(double angular_speed = 1.0) : speed_(angular_speed) {}
  void start(const Pose2D& pose, double now);
  bool active() const { return active_; }
  // The command for this step; the recovery ends (active() false) once a full turn is done.
  VelocityCommand step(const Pose2D& pose);
  double turned() const { return turned_; }
  double startedAt() const { return started_; }

 private:
  double speed_;
  bool active_ = false;
  double turned_ = 0.0, last_yaw_ = 0.0, started_ = 0.0;
};

}  // namespace planning
}  // namespace stage_like_sim
