// The navigator's move_base action client (doc/thesis_choices.md item 6). In lockstep (doc/interfaces.md) the planner is
// idle during the navigator's stage of a step, so a goal is accepted and a cancel confirmed before
// the next step: both are waited for (wall time), and a goal the planner's count has finished
// (lockstep_view.h) is waited for until its result is in.
#pragma once
#include <cstdint>

#include <actionlib/client/simple_action_client.h>
#include <move_base_msgs/MoveBaseAction.h>

#include "partial_map/goal_loop_io.h"
#include "partial_map/lockstep_view.h"

namespace partial_map {

class PlannerClient {
 public:
  PlannerClient(bool lockstep, double wait_s) : client_("move_base", true), lockstep_(lockstep), wait_s_(wait_s) {}
  bool connected() const { return client_.isServerConnected(); }
  void send(const GoalPose& goal, const ros::Time& stamp);
  void cancel();
  // The current goal's state; `counted_finished`: goal number `counted_finished` (1-based) is done by
  // the planner's lockstep count, 0 when not.
  PlannerStatus status(std::uint64_t counted_finished);

 private:
  actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction> client_;
  bool lockstep_;
  double wait_s_;
};

}  // namespace partial_map
