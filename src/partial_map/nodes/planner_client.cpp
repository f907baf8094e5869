#include "planner_client.h"

#include "ros_conversions.h"
#include "wall_clock.h"

namespace partial_map {

using State = actionlib::SimpleClientGoalState;

void PlannerClient::send(const GoalPose& goal, const ros::Time& stamp) {
  move_base_msgs::MoveBaseGoal g;
  g.target_pose.header.frame_id = goal.frame_id;
  g.target_pose.header.stamp = stamp;
  g.target_pose.pose = toPoseMsg(goal);
  client_.sendGoal(g);
  if (lockstep_ && !waitWall([&] { return client_.getState() != State::PENDING; }, wait_s_))
    ROS_ERROR("navigator: move_base did not accept the goal to (%.2f, %.2f) within %.0f s", goal.position.x,
              goal.position.y, wait_s_);
}

void PlannerClient::cancel() {
  client_.cancelGoal();
  if (lockstep_ && !waitWall([&] { return client_.getState().isDone(); }, wait_s_))
    ROS_ERROR("navigator: move_base did not confirm the cancel within %.0f s", wait_s_);
}

PlannerStatus PlannerClient::status(std::uint64_t counted_finished) {
  PlannerStatus p;
  p.connected = client_.isServerConnected();
  if (lockstep_ && counted_finished > 0 && !waitWall([&] { return client_.getState().isDone(); }, wait_s_))
    ROS_ERROR("navigator: the planner finished goal %llu but its result did not arrive",
              static_cast<unsigned long long>(counted_finished));
  const State state = client_.getState();
  p.done = state.isDone();
  p.succeeded = state == State::SUCCEEDED;
  p.text = state.toString() + ": " + state.getText();
  return p;
}

}  // namespace partial_map
