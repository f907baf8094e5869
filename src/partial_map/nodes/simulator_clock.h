// The navigator's hold on simulated time in sync mode (doc/thesis_choices.md item 7): the simulator is paused while
// a goal is computed and resumed when the goal loop says so.
#pragma once
#include <ros/ros.h>

namespace partial_map {

// /simulator/pause and /simulator/resume over persistent connections: a pause/resume pair per goal
// request would otherwise cost two master look-ups and two TCP connections each time, all while the
// simulated time stands still. A broken connection (simulator restarted) is re-opened once.
class SimulatorClock {
 public:
  explicit SimulatorClock(ros::NodeHandle& nh);
  void pause() { call(pause_); }
  void resume() { call(resume_); }

 private:
  void call(ros::ServiceClient& c);
  ros::NodeHandle nh_;
  ros::ServiceClient pause_, resume_;
};

}  // namespace partial_map
