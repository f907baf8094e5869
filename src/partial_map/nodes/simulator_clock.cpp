#include "simulator_clock.h"

#include <std_srvs/Empty.h>

namespace partial_map {

SimulatorClock::SimulatorClock(ros::NodeHandle& nh)
    : nh_(nh),
      pause_(nh.serviceClient<std_srvs::Empty>("/simulator/pause", true)),
      resume_(nh.serviceClient<std_srvs::Empty>("/simulator/resume", true)) {}

void SimulatorClock::call(ros::ServiceClient& c) {
  std_srvs::Empty e;
  if (c.isValid() && c.call(e)) return;
  c = nh_.serviceClient<std_srvs::Empty>(c.getService(), true);
  if (c.exists() && !c.call(e)) ROS_WARN("navigator: %s failed", c.getService().c_str());
}

}  // namespace partial_map
