#include "navigator_params.h"

#include <ros/console.h>
#include <ros/this_node.h>

#include "partial_map/run_arguments.h"

namespace partial_map {

NavigatorSettings loadNavigatorSettings(ros::NodeHandle& pnh) {
  NavigatorSettings s;
  GoalLoopParams& p = s.loop;
  pnh.param<std::string>("strategy", s.identity.strategy, "layout");
  pnh.param("alpha", s.identity.alpha, 0.5);
  pnh.param<std::string>("world", s.identity.world, "");
  int seed;
  pnh.param("seed", seed, 0);
  s.identity.seed = seed;
  pnh.param("sync", p.sync, false);
  pnh.param("lockstep", p.lockstep, false);
  pnh.param("time_limit", p.time_limit, 0.0);
  pnh.param("sample_period", p.sample_period, 1.0);
  pnh.param("replan_period", p.replan_period, 5.0);
  // In sync mode the clock stands still while a goal is computed, so a goal computed ahead of
  // time gains no simulated time over one computed on arrival (from a fresher map); the
  // periodic request then only checks that the goal's frontier is still there.
  pnh.param("precompute_next_goal", p.precompute_next_goal, !p.sync);
  // 0 = none: progress_timeout decides when a goal the robot does not get closer to has failed,
  // so a far goal the robot keeps driving to is not failed (and blacklisted) after a fixed time.
  pnh.param("goal_timeout", p.goal_timeout, 0.0);
  pnh.param("progress_timeout", p.progress_timeout, 30.0);
  pnh.param("progress_distance", p.progress_distance, 0.5);
  pnh.param("same_goal_radius", p.same_goal_radius, 0.5);
  pnh.param("preempt_confirmations", p.preempt_confirmations, 2);
  pnh.param("goal_frontier_slack", p.goal_frontier_slack, 0.1);
  pnh.param("max_goal_repeats", p.max_goal_repeats, 2);
  pnh.param("preempt_explored_goals", p.preempt_explored_goals, true);
  pnh.param("max_request_failures", p.max_request_failures, 20);
  pnh.param("move_base_lost_timeout", p.planner_lost_timeout, 10.0);
  pnh.param("decision_log", p.decision_log, true);
  pnh.param("return_to_start", p.return_to_start, false);
  pnh.param("return_timeout", p.return_timeout, 600.0);
  pnh.param<std::string>("plan_topic", s.plan_topic, "move_base/plan");
  pnh.param("shutdown_when_done", s.shutdown_when_done, true);
  pnh.param<std::string>("results_dir", s.results_dir, "");
  pnh.param<std::string>("map_frame", s.map_frame, "map");
  pnh.param<std::string>("robot_frame", s.robot_frame, "base_link");
  pnh.param<std::string>("next_goal_service", s.next_goal_service, "/exploration/next_goal");
  pnh.param<std::string>("ground_truth_service", s.ground_truth_service, "/simulator/ground_truth");
  pnh.param("ground_truth_wait", s.ground_truth_wait, 20.0);
  pnh.param<std::string>("map_alignment_service", s.map_alignment_service, "/simulator/map_alignment");
  pnh.param<std::string>("layout_service", s.layout_service, "/map_analyzer/predict_layout");
  pnh.param("layout_service_wait", s.layout_service_wait, 60.0);
  pnh.param("lockstep_input_timeout", s.lockstep_input_timeout, 10.0);
  pnh.param("next_goal_wait", s.next_goal_wait, 30.0);
  s.lockstep_name = pnh.param<std::string>("lockstep_name", ros::this_node::getName().substr(1));
  return s;
}

bool runArgumentsUsable(ros::NodeHandle& pnh) {
  const NavigatorSettings s = loadNavigatorSettings(pnh);
  const std::string error = checkRunArguments(s.identity.strategy, s.identity.alpha, s.loop.time_limit);
  if (!error.empty()) ROS_FATAL("navigator: %s", error.c_str());
  return error.empty();
}

}  // namespace partial_map
