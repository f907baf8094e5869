#include "run_measurements.h"

#include <explore_msgs/GetGroundTruth.h>
#include <explore_msgs/MeasureMapAlignment.h>
#include <ros/ros.h>

#include "ros_conversions.h"
#include "wall_clock.h"

namespace partial_map {

void RunMeasurements::onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  map_ = msg;
  ++map_count_;
}

void RunMeasurements::onGroundTruthPose(const nav_msgs::Odometry::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  distance_.update(msg->pose.pose.position.x, msg->pose.pose.position.y);
  last_truth_ = msg;
}

nav_msgs::OccupancyGrid::ConstPtr RunMeasurements::map() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return map_;
}

unsigned long RunMeasurements::mapCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return map_count_;
}

bool RunMeasurements::mapAtLeast(std::uint64_t stamp_ns) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return map_ && map_->header.stamp.toNSec() >= stamp_ns;
}

bool RunMeasurements::truthAtLeast(const ros::Time& stamp) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_truth_ && last_truth_->header.stamp >= stamp;
}

bool RunMeasurements::loadGroundTruth(const std::string& service) {
  explore_msgs::GetGroundTruth gt;
  if (!ros::service::exists(service, false) || !ros::service::call(service, gt)) return false;
  GridMap reachable;
  std::string error;
  if (!toGridMap(gt.response.reachable, &reachable, &error)) {
    ROS_ERROR("navigator: unusable ground truth from %s: %s", service.c_str(), error.c_str());
    return false;
  }
  start_in_world_ = toPose2(gt.response.start_pose);
  meter_.emplace(reachable, *start_in_world_);
  ROS_INFO("navigator: ground truth has %zu reachable cells (%.1f m^2)", meter_->reachableCells(),
           gt.response.reachable_area_m2);
  return true;
}

RunMoment RunMeasurements::measure() {
  nav_msgs::OccupancyGrid::ConstPtr map;
  RunMoment m;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    map = map_;
    m.distance_m = distance_.distance();
  }
  // The explored share only changes with a new /map; at high real-time factors several samples
  // fall between two maps, and converting a large map and testing every reachable cell is not free.
  if (map != pct_map_) {
    double pct = 0.0;
    GridMap grid;
    std::string error;
    if (meter_ && map && toGridMap(*map, &grid, &error)) pct = meter_->exploredPct(grid);
    last_pct_ = pct;
    pct_map_ = map;
  }
  m.explored_pct = last_pct_;
  return m;
}

void RunMeasurements::sampleLocalization(const tf2_ros::Buffer& tf, const std::string& map_frame,
                                         const std::string& robot_frame, double wait_s) {
  nav_msgs::Odometry::ConstPtr truth;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    truth = last_truth_;
  }
  if (!start_in_world_ || !truth || truth->header.stamp == last_truth_stamp_) return;
  if (wait_s > 0.0) waitWall([&] { return tf.canTransform(map_frame, robot_frame, truth->header.stamp); }, wait_s);
  try {
    const auto t = tf.lookupTransform(map_frame, robot_frame, truth->header.stamp);
    const Pose2 true_in_map = worldToStartFrame(*start_in_world_, toPose2(truth->pose.pose));
    localization_.add(true_in_map, Pose2{t.transform.translation.x, t.transform.translation.y, yawOf(t.transform.rotation)});
    last_truth_stamp_ = truth->header.stamp;
  } catch (const tf2::TransformException&) {
  }
}

std::optional<MapAlignment> RunMeasurements::mapAlignment(const std::string& service) const {
  const nav_msgs::OccupancyGrid::ConstPtr m = map();
  if (!m || !ros::service::exists(service, false)) return std::nullopt;
  explore_msgs::MeasureMapAlignment call;
  call.request.map = *m;
  if (!ros::service::call(service, call) || !call.response.success) {
    ROS_WARN("navigator: no map alignment from %s: %s", service.c_str(),
             call.response.message.empty() ? "the call failed" : call.response.message.c_str());
    return std::nullopt;
  }
  if (call.response.occupied_cells == 0) return std::nullopt;  // no wall mapped: nothing to align (stays null)
  return MapAlignment{static_cast<std::size_t>(call.response.occupied_cells), call.response.within_1_cell,
                      call.response.within_2_cells};
}

}  // namespace partial_map
