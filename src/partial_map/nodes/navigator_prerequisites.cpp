#include "navigator_prerequisites.h"

#include <ros/ros.h>

#include "partial_map/strategies/strategy_factory.h"
#include "wall_clock.h"

namespace partial_map {

void NavigatorPrerequisites::waiting(const std::string& what) {
  if (wallNow() - last_wait_log_ < 5.0) return;
  last_wait_log_ = wallNow();
  ROS_INFO("navigator: waiting for %s", what.c_str());
}

bool NavigatorPrerequisites::ready() {
  if (init_wall_ < 0) init_wall_ = wallNow();
  if (!planner_connected_()) {
    waiting("the move_base action server");
    return false;
  }
  if (!measurements_->haveGroundTruth() && !measurements_->loadGroundTruth(s_.ground_truth_service)) {
    if (wallNow() - init_wall_ < s_.ground_truth_wait) {
      waiting(s_.ground_truth_service);
      return false;
    }
    ROS_WARN_ONCE("navigator: no ground truth (%s); explored_pct will stay 0", s_.ground_truth_service.c_str());
  }
  // The layout strategies would only fall back while the analyzer is still starting (its Python
  // imports take seconds), so wait for it, up to layout_service_wait.
  if (strategyUsesLayout(s_.identity.strategy) && !ros::service::exists(s_.layout_service, false)) {
    if (wallNow() - init_wall_ < s_.layout_service_wait) {
      waiting(s_.layout_service);
      return false;
    }
    ROS_WARN_ONCE("navigator: %s is not up after %.0f s; starting anyway (nbv fallbacks)", s_.layout_service.c_str(),
                  s_.layout_service_wait);
  }
  return true;
}

}  // namespace partial_map
