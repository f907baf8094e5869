// The navigator's message translation: a next_goal answer into the goal loop's GoalAnswer
// (goal_answer.h), the loop's status into explore_msgs/ExplorationStatus, and an answer's frontiers
// into explore_lite's explore/frontiers markers.
#pragma once
#include <string>

#include <explore_msgs/ExplorationStatus.h>
#include <explore_msgs/GetNextGoal.h>
#include <visualization_msgs/MarkerArray.h>

#include "partial_map/goal_answer.h"
#include "partial_map/goal_loop_io.h"

namespace partial_map {

// `ok`: the call went through; `map_count`: the navigator's /map count when it asked.
GoalAnswer toGoalAnswer(const explore_msgs::GetNextGoal& srv, bool ok, unsigned long map_count);

explore_msgs::ExplorationStatus toStatusMsg(const StatusReport& s, const ros::Time& stamp);

// Every frontier of the answer as points, the chosen one green, the others blue, the ones the
// frontier rules dropped red (namespace "dropped"); after a DELETEALL of the previous ones.
visualization_msgs::MarkerArray frontierMarkers(const explore_msgs::GetNextGoal::Response& res,
                                                const std::string& default_frame, const ros::Time& stamp);

}  // namespace partial_map
