// What the navigator's node hands the goal loop (goal_loop.h) and what it asks the node to do, without
// ROS. The node translates messages into these and these into messages, service calls and files.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "partial_map/goal_answer.h"
#include "partial_map/goal_pose.h"
#include "partial_map/grid_map.h"

namespace partial_map {

// The moment an event happens at.
struct LoopClock {
  double t = 0.0;               // simulated s since the start (the node's ros::Time difference)
  double wall = 0.0;            // wall s (monotonic)
  unsigned long map_count = 0;  // /map messages received so far
};

// The planner's (move_base's) side of the current goal.
struct PlannerStatus {
  bool connected = true;   // its action server is up
  bool done = false;       // the goal is in a terminal state
  bool succeeded = false;  // ... and that state is SUCCEEDED
  std::string text;        // the terminal state and its text, as goals.csv gives a failure's reason
};

// Where the robot is against the current goal (explore_lite's progress_timeout): the robot (none
// without a pose) and the planner's newest global path when it was planned after the goal was sent.
struct ProgressSample {
  std::optional<Point2> robot;
  std::vector<Point2> plan;
  bool plan_after_goal = false;
};

struct TickInput {
  LoopClock clock;
  PlannerStatus planner;
  std::optional<ProgressSample> progress;  // when progressSampleDue()
  std::optional<Point2> robot;             // while returning() (map frame)
  std::optional<GoalAnswer> answer;        // free-running: the request's answer, once it is in
};

// The exploration status message (explore_msgs/ExplorationStatus) at a sample.
struct StatusReport {
  std::string state;  // exploring | computing_goal | paused | returning | finished
  std::string strategy, termination;
  double explored_pct = 0.0, distance_m = 0.0;
  unsigned goals_selected = 0, goals_failed = 0, layout_calls = 0, fallbacks = 0;
};

struct LoopAction {
  enum Type {
    kSendGoal,      // goal: to the planner (a new goal replaces the old one there)
    kCancelGoal,    // cancel the planner's goal
    kRequestGoal,   // ask exploration/next_goal: frontiers_only, blacklist; pause_sim first (sync)
    kResumeSim,     // /simulator/resume (sync mode: the clock stood still for a goal request)
    kDropRequest,   // the run is over: let the request in flight end (a few wall s), ignore its answer
    kSample,        // a timeseries sample was recorded: measure the localization error, publish status
    kStatus,        // publish status only
    kWriteResults,  // the run is over: write summary.json, timeseries.csv, goals.csv, decisions.jsonl
    kLogInfo,
    kLogWarn,
    kLogError,
  };
  Type type;
  GoalPose goal;
  bool frontiers_only = false, pause_sim = false;
  std::vector<Point2> blacklist;
  StatusReport status;
  std::string text;
};
using LoopActions = std::vector<LoopAction>;

}  // namespace partial_map
