// The navigator's end of the lockstep handshake (doc/interfaces.md; stage_like_sim README "Lockstep"): the
// simulator's steps addressed to it, one at a time and in order (LockstepStepFilter), and its answer
// to each with the earliest step it needs next, so the simulator can pass the others.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

#include <explore_msgs/LockstepStep.h>
#include <ros/ros.h>

#include "navigator_prerequisites.h"
#include "partial_map/lockstep_view.h"
#include "run_measurements.h"

namespace partial_map {

class LockstepConsumer {
 public:
  LockstepConsumer(ros::NodeHandle& nh, const std::string& name);
  // Joins the run (the answer for stamp 0) once what needs no simulated time is up (prerequisites)
  // and the inputs are connected (/clock, /tf from the simulator and grid_slam, /map, the
  // ground-truth pose): the simulator starts the clock only then, so the run starts at the same
  // step however long they took.
  void join(ros::NodeHandle& nh, NavigatorPrerequisites& prerequisites, const ros::Subscriber& map,
            const ros::Subscriber& truth);
  // Waits (wall time) until what the simulator and grid_slam published with `step` is in: the clock,
  // the ground-truth pose and the announced /map.
  static void awaitInputs(const explore_msgs::LockstepStep& step, const LockstepView& view,
                          const RunMeasurements& measurements, double wait_s);
  // The next step to handle, waiting up to 100 ms wall; null when none came.
  explore_msgs::LockstepStep::ConstPtr next();
  // Answers `step`; `next_ns`: the earliest step stamp needed next (none: every step).
  void answer(const explore_msgs::LockstepStep& step, const std::optional<std::uint64_t>& next_ns);
  // What the earlier stages announced for `step` (grid_slam's /map, the planner's goal counts).
  static LockstepView viewOf(const explore_msgs::LockstepStep& step);

 private:
  void onStep(const explore_msgs::LockstepStep::ConstPtr& m);

  LockstepStepFilter filter_;
  ros::Publisher done_pub_;
  ros::Subscriber step_sub_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<explore_msgs::LockstepStep::ConstPtr> steps_;
};

}  // namespace partial_map
