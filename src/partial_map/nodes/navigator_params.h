// The navigator's ROS parameters (README "navigator"): the goal loop's, and the node's own topics,
// services, frames and waits.
#pragma once
#include <string>

#include <ros/node_handle.h>

#include "partial_map/exploration_metrics.h"
#include "partial_map/goal_loop.h"

namespace partial_map {

struct NavigatorSettings {
  GoalLoopParams loop;
  RunSummary identity;  // world, strategy, alpha, seed
  std::string results_dir, plan_topic, map_frame, robot_frame;
  std::string next_goal_service, ground_truth_service, map_alignment_service, layout_service, lockstep_name;
  double ground_truth_wait = 20.0, layout_service_wait = 60.0, lockstep_input_timeout = 10.0;
  double next_goal_wait = 30.0;  // wall s a request waits for a gone exploration node to come back
  bool shutdown_when_done = true;
};

NavigatorSettings loadNavigatorSettings(ros::NodeHandle& pnh);

// False, after one ROS_FATAL line saying which, when the strategy, α or time limit cannot be used
// (a typo on the launch line; checkRunArguments).
bool runArgumentsUsable(ros::NodeHandle& pnh);

}  // namespace partial_map
