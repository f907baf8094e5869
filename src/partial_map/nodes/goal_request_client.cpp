#include "goal_request_client.h"

#include "navigator_messages.h"

namespace partial_map {

GoalRequestClient::GoalRequestClient(ros::NodeHandle& nh, const std::string& service, double wait_s)
    : nh_(nh), service_(service), wait_s_(wait_s),
      client_(std::make_shared<ros::ServiceClient>(nh.serviceClient<explore_msgs::GetNextGoal>(service, true))) {}

void GoalRequestClient::start(const explore_msgs::GetNextGoal& srv, unsigned long map_count) {
  Result job;
  job.srv = srv;
  job.map_count = map_count;
  // Only one request runs at a time, so the task owns the client while it runs.
  auto client = client_;
  ros::NodeHandle nh = nh_;
  const std::string service = service_;
  const double wait_s = wait_s_;
  request_ = std::async(std::launch::async, [job, client, nh, service, wait_s]() mutable {
    if (client->isValid() && client->call(job.srv)) {
      job.ok = true;
      return job;
    }
    job.interrupted = true;
    // The node died (or is restarting): wait for its service in wall time (waitForService), not in
    // simulated time, which stands still in sync mode.
    if (!ros::service::exists(service, false) && wait_s > 0.0) {
      ROS_WARN("navigator: %s is gone; waiting up to %.0f s for it to come back", service.c_str(), wait_s);
      if (ros::service::waitForService(service, ros::Duration(wait_s)))
        ROS_INFO("navigator: %s is back; asking again", service.c_str());
    }
    *client = nh.serviceClient<explore_msgs::GetNextGoal>(service, true);
    job.ok = client->exists() && client->call(job.srv);
    return job;
  });
}

void GoalRequestClient::waitFor(double seconds) const {
  if (valid()) request_.wait_for(std::chrono::duration<double>(seconds));
}

GoalAnswer GoalRequestClient::take(explore_msgs::GetNextGoal::Response* raw) {
  Result r = request_.get();
  if (raw) *raw = r.srv.response;
  GoalAnswer a = toGoalAnswer(r.srv, r.ok, r.map_count);
  a.interrupted = r.interrupted;
  return a;
}

}  // namespace partial_map
