// The navigator's exploration/next_goal client (doc/interfaces.md): one request at a time, made asynchronously
// so the robot keeps driving while a goal is computed (thesis §5.3), over one persistent connection
// that is re-opened when it broke (exploration restarted).
#pragma once
#include <future>
#include <memory>
#include <string>

#include <explore_msgs/GetNextGoal.h>
#include <ros/ros.h>

#include "partial_map/goal_answer.h"

namespace partial_map {

class GoalRequestClient {
 public:
  GoalRequestClient(ros::NodeHandle& nh, const std::string& service);
  // Sends `srv` (the map count of its map recorded with it).
  void start(const explore_msgs::GetNextGoal& srv, unsigned long map_count);
  bool valid() const { return request_.valid(); }
  bool ready() const { return valid() && request_.wait_for(std::chrono::seconds(0)) == std::future_status::ready; }
  void waitFor(double seconds) const;
  // The answer (waits for it); the request's raw response in `*raw` when given.
  GoalAnswer take(explore_msgs::GetNextGoal::Response* raw);

 private:
  struct Result {
    explore_msgs::GetNextGoal srv;
    bool ok = false;
    unsigned long map_count = 0;
  };
  ros::NodeHandle nh_;
  std::string service_;
  std::shared_ptr<ros::ServiceClient> client_;
  std::future<Result> request_;
};

}  // namespace partial_map
