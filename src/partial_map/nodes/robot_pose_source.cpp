#include "robot_pose_source.h"

#include "ros_conversions.h"
#include "wall_clock.h"

namespace partial_map {

bool RobotPoseSource::pose(const ros::Time& step, geometry_msgs::PoseStamped* pose) {
  const ros::Time at = lockstep_ ? step : ros::Time(0);
  if (lockstep_) waitWall([&] { return buffer_.canTransform(map_frame_, robot_frame_, at); }, wait_s_);
  try {
    const auto t = buffer_.lookupTransform(map_frame_, robot_frame_, at);
    pose->header.frame_id = map_frame_;
    pose->header.stamp = t.header.stamp;
    pose->pose.position.x = t.transform.translation.x;
    pose->pose.position.y = t.transform.translation.y;
    pose->pose.orientation = t.transform.rotation;
    return true;
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "navigator: no %s -> %s transform yet: %s", map_frame_.c_str(), robot_frame_.c_str(), e.what());
    return false;
  }
}

std::optional<Point2> RobotPoseSource::position(const ros::Time& step) {
  geometry_msgs::PoseStamped p;
  if (!pose(step, &p)) return std::nullopt;
  return toPoint2(p.pose.position);
}

}  // namespace partial_map
