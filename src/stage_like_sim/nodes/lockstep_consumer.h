// The consumer's side of the lockstep handshake (README "Lockstep"; doc/interfaces.md) for grid_slam and the
// planner: the /simulator/step messages meant for this node, handled one at a time on a thread of
// their own (so the handler may wait for inputs the node's other callbacks receive), the answer on
// /simulator/step_done, and the waits every consumer needs. Every wait is bounded in wall time, so a
// dead peer costs a logged timeout, never a hang; the simulator's watchdog is the backstop.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include <explore_msgs/LockstepDone.h>
#include <explore_msgs/LockstepStep.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>

#include "stage_like_sim/lockstep/lockstep_barrier.h"

namespace lockstep_consumer {

using Counters = std::map<std::string, std::uint64_t>;

// Polls `ready` until it holds or `wall_timeout_s` wall seconds have passed (ros::Duration would
// wait for simulated time, which stands still until this node answers).
inline bool waitFor(const std::function<bool()>& ready, double wall_timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wall_timeout_s);
  while (!ready()) {
    if (!ros::ok() || std::chrono::steady_clock::now() > deadline) return ready();
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

// /clock and /simulator/step come on different connections: wait until ros::Time::now() has reached
// the step, so everything stamped with now() while handling it carries the step's time.
inline bool waitForClock(const ros::Time& t, double wall_timeout_s) {
  return waitFor([&] { return ros::Time::now() >= t; }, wall_timeout_s);
}

// tf2's own timeout sleeps in simulated time (a deadlock here): poll canTransform at the exact stamp.
inline bool waitForTransform(const tf2_ros::Buffer& buffer, const std::string& target, const std::string& source,
                             const ros::Time& stamp, double wall_timeout_s, std::string* error) {
  return waitFor([&] { return buffer.canTransform(target, source, stamp, error); }, wall_timeout_s);
}

// The value `key` that consumer `who` announced with its newest answer, as the step message passes it on.
inline bool announced(const explore_msgs::LockstepStep& step, const std::string& who, const std::string& key,
                      std::uint64_t* value) {
  for (const auto& d : step.done) {
    if (d.consumer != who) continue;
    for (std::size_t i = 0; i < d.keys.size() && i < d.values.size(); ++i)
      if (d.keys[i] == key) {
        *value = d.values[i];
        return true;
      }
  }
  return false;
}

template <class M>
void ignore(const boost::shared_ptr<const M>&) {}

class LockstepConsumer {
 public:
  using Handler = std::function<void(const explore_msgs::LockstepStep&)>;

  // name: as in the simulator's ~lockstep_consumers. The handler must end with done(step.stamp, ...).
  LockstepConsumer(ros::NodeHandle& nh, const std::string& name, Handler handler)
      : name_(name), handler_(std::move(handler)), spinner_(1, &queue_) {
    done_pub_ = nh.advertise<explore_msgs::LockstepDone>("/simulator/step_done", 10, true);
    // Its own topic: the shared /simulator/step would bring every stage's messages (answered in
    // join(), so the simulator sends this consumer's there).
    ros::SubscribeOptions ops = ros::SubscribeOptions::create<explore_msgs::LockstepStep>(
        "/simulator/step/" + name_, 10, [this](const explore_msgs::LockstepStep::ConstPtr& m) { onStep(*m); },
        ros::VoidPtr(), &queue_);
    step_sub_ = nh.subscribe(ops);
    spinner_.start();
  }
  ~LockstepConsumer() { spinner_.stop(); }

  const std::string& name() const { return name_; }

  // Joins: once `connected` holds (the node's input subscriptions have their publishers, so nothing
  // the simulator publishes from the first step on is lost; latched topics would not cover /tf), the
  // answer for stamp 0 tells the simulator this consumer is there. The simulator runs no physics
  // before every consumer has joined (~lockstep_start_timeout).
  void join(const std::function<bool()>& connected, double wall_timeout_s) {
    if (!waitFor([&] { return connected() && step_sub_.getNumPublishers() >= 1; }, wall_timeout_s))
      ROS_ERROR("%s: lockstep: inputs still not connected after %.0f s; joining anyway", name_.c_str(), wall_timeout_s);
    done(ros::Time(0), {{stage_like_sim::lockstep::LockstepBarrier::kOwnStepTopic, 1}});
  }

  // join() once /clock, /tf (at least `tf_publishers` publishers: the simulator's odometry and the
  // map -> odom publisher; roscpp counts the node's own) and `ready` (the node's other inputs) are
  // connected. The probes share roscpp's connection of the topic, so their counts are the node's.
  void joinWhenConnected(ros::NodeHandle& nh, unsigned tf_publishers, const std::function<bool()>& ready,
                         double wall_timeout_s) {
    ros::Subscriber clock = nh.subscribe("/clock", 1, &ignore<rosgraph_msgs::Clock>);
    ros::Subscriber tf = nh.subscribe("/tf", 1, &ignore<tf2_msgs::TFMessage>);
    join([&] { return clock.getNumPublishers() >= 1 && tf.getNumPublishers() >= tf_publishers && ready(); },
         wall_timeout_s);
  }

  void done(const ros::Time& stamp, const Counters& counters) {
    explore_msgs::LockstepDone d;
    d.consumer = name_;
    d.stamp = stamp;
    for (const auto& kv : counters) {
      d.keys.push_back(kv.first);
      d.values.push_back(kv.second);
    }
    done_pub_.publish(d);
    if (!stamp.isZero()) last_ = stamp;
  }

 private:
  void onStep(const explore_msgs::LockstepStep& m) {
    bool mine = false;
    for (const auto& c : m.consumers) mine |= c == name_;
    if (!mine || (!last_.isZero() && m.stamp <= last_)) return;  // another stage's, or one already answered
    handler_(m);
  }

  std::string name_;
  Handler handler_;
  ros::CallbackQueue queue_;
  ros::AsyncSpinner spinner_;
  ros::Publisher done_pub_;
  ros::Subscriber step_sub_;
  ros::Time last_;
};

}  // namespace lockstep_consumer
