#include "goal_request_client.h"

#include "navigator_messages.h"

namespace partial_map {

GoalRequestClient::GoalRequestClient(ros::NodeHandle& nh, const std::string& service)
    : nh_(nh), service_(service),
      client_(std::make_shared<ros::ServiceClient>(nh.serviceClient<explore_msgs::GetNextGoal>(service, true))) {}

void GoalRequestClient::start(const explore_msgs::GetNextGoal& srv, unsigned long map_count) {
  Result job;
  job.srv = srv;
  job.map_count = map_count;
  // Only one request runs at a time, so the task owns the client while it runs.
  auto client = client_;
  ros::NodeHandle nh = nh_;
  const std::string service = service_;
  request_ = std::async(std::launch::async, [job, client, nh, service]() mutable {
    if (client->isValid() && client->call(job.srv)) {
      job.ok = true;
      return job;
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
  return toGoalAnswer(r.srv, r.ok, r.map_count);
}

}  // namespace partial_map
