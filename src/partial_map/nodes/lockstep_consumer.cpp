#include "lockstep_consumer.h"

#include <explore_msgs/LockstepDone.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_msgs/TFMessage.h>

#include "wall_clock.h"

namespace partial_map {

namespace {
// A subscription only there to count a topic's publishers (it shares the node's connection).
template <class M>
void ignoreMessage(const boost::shared_ptr<const M>&) {}
}  // namespace

LockstepConsumer::LockstepConsumer(ros::NodeHandle& nh, const std::string& name) : filter_(name) {
  done_pub_ = nh.advertise<explore_msgs::LockstepDone>("/simulator/step_done", 10, true);
  step_sub_ = nh.subscribe("/simulator/step", 10, &LockstepConsumer::onStep, this);
}

void LockstepConsumer::onStep(const explore_msgs::LockstepStep::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  steps_.push_back(m);
  cv_.notify_all();
}

void LockstepConsumer::join(ros::NodeHandle& nh, NavigatorPrerequisites& prerequisites, const ros::Subscriber& map,
                            const ros::Subscriber& truth) {
  ros::Subscriber clock = nh.subscribe("/clock", 1, &ignoreMessage<rosgraph_msgs::Clock>);
  ros::Subscriber tf = nh.subscribe("/tf", 1, &ignoreMessage<tf2_msgs::TFMessage>);
  while (ros::ok() && !prerequisites.ready()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (!waitWall([&] {
        const bool ok = clock.getNumPublishers() >= 1 && tf.getNumPublishers() >= 2 && map.getNumPublishers() >= 1 &&
                        truth.getNumPublishers() >= 1 && step_sub_.getNumPublishers() >= 1;
        if (!ok)
          prerequisites.waiting("/clock, /tf (" + std::to_string(tf.getNumPublishers()) + " of 2 publishers), /map, " +
                                "/base_pose_ground_truth and /simulator/step to connect");
        return ok;
      }, 60.0))
    ROS_ERROR("navigator: lockstep: inputs still not connected after 60 s; joining anyway");
  explore_msgs::LockstepDone hello;
  hello.consumer = filter_.name();
  done_pub_.publish(hello);
}

explore_msgs::LockstepStep::ConstPtr LockstepConsumer::next() {
  explore_msgs::LockstepStep::ConstPtr m;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, std::chrono::milliseconds(100), [&] { return !steps_.empty(); });
    if (steps_.empty()) return nullptr;
    m = steps_.front();
    steps_.pop_front();
  }
  if (!filter_.accept(static_cast<std::int64_t>(m->stamp.toNSec()), m->consumers)) return nullptr;
  return m;
}

void LockstepConsumer::answer(const explore_msgs::LockstepStep& step, const std::optional<std::uint64_t>& next_ns) {
  explore_msgs::LockstepDone d;
  d.consumer = filter_.name();
  d.stamp = step.stamp;
  if (next_ns) {
    d.keys.push_back("next_step");
    d.values.push_back(*next_ns);
  }
  done_pub_.publish(d);
  filter_.answered(static_cast<std::int64_t>(step.stamp.toNSec()));
}

void LockstepConsumer::awaitInputs(const explore_msgs::LockstepStep& m, const LockstepView& view,
                                   const RunMeasurements& measurements, double wait_s) {
  if (!waitWall([&] { return ros::Time::now() >= m.stamp; }, wait_s))
    ROS_ERROR("navigator: /clock did not reach the step at %.3f s", m.stamp.toSec());
  if (m.odom && !waitWall([&] { return measurements.truthAtLeast(m.stamp); }, wait_s))
    ROS_ERROR("navigator: /base_pose_ground_truth of the step at %.3f s did not arrive", m.stamp.toSec());
  const std::uint64_t map_ns = view.max("map_stamp");
  if (map_ns > 0 && !waitWall([&] { return measurements.mapAtLeast(map_ns); }, wait_s))
    ROS_ERROR("navigator: the /map announced by grid_slam for the step at %.3f s did not arrive", m.stamp.toSec());
}

LockstepView LockstepConsumer::viewOf(const explore_msgs::LockstepStep& step) {
  LockstepView view;
  for (const auto& d : step.done) view.add(d.consumer, d.keys, d.values);
  return view;
}

}  // namespace partial_map
