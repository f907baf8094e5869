// Toolchain fixture node: owns /clock (as the simulator does) and answers
// explore_msgs/GetNextGoal with the centroid of the unknown cells, so the
// toolchain rostest proves C++ <-> Python service exchange under use_sim_time.
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <explore_msgs/GetNextGoal.h>
#include "integration_tests/unknown_centroid.h"

namespace {

bool answer(explore_msgs::GetNextGoal::Request& req, explore_msgs::GetNextGoal::Response& res) {
  const auto& info = req.map.info;
  auto c = integration_tests::unknownCentroid(req.map.data, info.width, info.height);
  if (!c.found) {
    res.status = explore_msgs::GetNextGoal::Response::NO_FRONTIERS;
    return true;
  }
  res.status = explore_msgs::GetNextGoal::Response::GOAL;
  res.goal.header.frame_id = req.map.header.frame_id;
  res.goal.header.stamp = ros::Time::now();  // simulated time, from our own /clock
  res.goal.pose.position.x = info.origin.position.x + (c.col + 0.5) * info.resolution;
  res.goal.pose.position.y = info.origin.position.y + (c.row + 0.5) * info.resolution;
  res.goal.pose.orientation.w = 1.0;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "toolchain_goal_server");
  ros::NodeHandle nh, pnh("~");
  double factor = pnh.param("real_time_factor", 10.0);
  ros::Publisher clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
  const ros::WallTime wall0 = ros::WallTime::now();
  const double sim0 = 1000.0;
  // A sim-time timer would never fire before the first /clock: use a wall timer.
  ros::WallTimer timer = nh.createWallTimer(ros::WallDuration(0.01), [&](const ros::WallTimerEvent&) {
    rosgraph_msgs::Clock msg;
    msg.clock = ros::Time(sim0 + factor * (ros::WallTime::now() - wall0).toSec());
    clock_pub.publish(msg);
  });
  // Offer the service only once our own /clock has come back to us, so no answer is stamped 0
  // (the subscription to /clock connects a moment after the first publication).
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::ok() && ros::Time::now().isZero() && ros::WallTime::now() < give_up) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  ros::ServiceServer srv = nh.advertiseService("toolchain/next_goal", answer);
  ros::spin();
  return 0;
}
