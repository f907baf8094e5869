// The planner's newest global path (move_base/plan) as the goal loop's progress sample: its length is the
// distance still to drive (~progress_timeout, doc/navigator.md). Kept apart from the node so the node only
// routes events.
#pragma once
#include <mutex>
#include <optional>
#include <string>

#include <nav_msgs/Path.h>
#include <ros/ros.h>

#include "partial_map/goal_loop_io.h"
#include "ros_conversions.h"

namespace partial_map {

class PlannerPathSource {
 public:
  void subscribe(ros::NodeHandle& nh, const std::string& topic) {
    sub_ = nh.subscribe(topic, 1, &PlannerPathSource::onPlan, this);
  }

  // The newest path from the robot at `robot`; `plan_after_goal` says whether it was planned for the goal
  // sent at `goal_sent` (a path for the previous goal says nothing about this one).
  ProgressSample sample(const std::optional<Point2>& robot, const ros::Time& goal_sent) const {
    ProgressSample s;
    s.robot = robot;
    std::lock_guard<std::mutex> lock(mutex_);
    if (!plan_) return s;
    for (const auto& p : plan_->poses) s.plan.push_back(toPoint2(p.pose.position));
    s.plan_after_goal = plan_->header.stamp >= goal_sent;
    return s;
  }

 private:
  void onPlan(const nav_msgs::Path::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    plan_ = msg;
  }

  mutable std::mutex mutex_;
  nav_msgs::Path::ConstPtr plan_;
  ros::Subscriber sub_;
};

}  // namespace partial_map
