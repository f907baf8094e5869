// The navigator's exploration/next_goal client (doc/interfaces.md): one request at a time, made asynchronously
// so the robot keeps driving while a goal is computed (thesis §5.3), over one persistent connection
// that is re-opened when it broke. When the exploration node is gone (it died; explore.launch
// respawns it) the request waits up to `wait_s` wall seconds for the service to come back and is
// then made again, so a restart costs no goal; the answer says it was interrupted (summary.json
// next_goal_failures, doc/navigator.md). In sync mode the clock stands still meanwhile.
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
  GoalRequestClient(ros::NodeHandle& nh, const std::string& service, double wait_s);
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
    bool interrupted = false;  // the first call failed
    unsigned long map_count = 0;
  };
  ros::NodeHandle nh_;
  std::string service_;
  double wait_s_;
  std::shared_ptr<ros::ServiceClient> client_;
  std::future<Result> request_;
};

}  // namespace partial_map
