// What the navigator needs up before a run starts that does not depend on simulated time: the
// planner's action server, the simulator's ground truth and, for the layout strategies, the layout
// service, each waited for up to a wall-clock limit. Waits are logged at most every 5 wall s:
// ROS_INFO_THROTTLE counts in simulated time, which stands still (lockstep before the start, sync
// pauses).
#pragma once
#include <functional>
#include <string>

#include "navigator_params.h"
#include "run_measurements.h"

namespace partial_map {

class NavigatorPrerequisites {
 public:
  NavigatorPrerequisites(const NavigatorSettings& settings, RunMeasurements* measurements,
                         std::function<bool()> planner_connected)
      : s_(settings), measurements_(measurements), planner_connected_(std::move(planner_connected)) {}
  // True once all are up (or their wait is over); call it again until then.
  bool ready();
  void waiting(const std::string& what);

 private:
  const NavigatorSettings& s_;
  RunMeasurements* measurements_;
  std::function<bool()> planner_connected_;
  double init_wall_ = -1.0, last_wait_log_ = -1e9;
};

}  // namespace partial_map
