// gmapping's linearUpdate / angularUpdate rule: a scan is processed only once the
// robot has travelled `linear_update` metres or turned `angular_update` radians
// (accumulated along the odometry path) since the last processed scan, so the
// cost of SLAM follows the distance travelled, not the simulated seconds.
#pragma once

#include "stage_like_sim/geometry/pose2d.h"

namespace stage_like_sim {
namespace slam {

class MotionGate {
 public:
  // temporal_update > 0 also processes a scan after that many seconds without motion updates
  // (gmapping's temporalUpdate; disabled when <= 0).
  MotionGate(double linear_update, double angular_update, double temporal_update = -1.0);

  // Feeds the odometry pose of a new scan; true when the scan should be processed.
  // The first call always returns true.
  bool shouldProcess(const Pose2D& odom, double stamp);
  // Resets the accumulators after a scan was processed.
  void markProcessed(double stamp);

  double travelled() const { return linear_; }
  double turned() const { return angular_; }

 private:
  double linear_update_;
  double angular_update_;
  double temporal_update_;
  bool first_ = true;
  bool have_last_ = false;
  Pose2D last_odom_;
  double last_processed_stamp_ = 0.0;
  double linear_ = 0.0;
  double angular_ = 0.0;
};

}  // namespace slam
}  // namespace stage_like_sim
