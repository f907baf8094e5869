// The navigator's measurements against the ground truth (thesis §6.1.2, doc/interfaces.md, Measurements), a ROS adapter
// over exploration_metrics.h: it keeps the newest /map and ground-truth pose, loads the simulator's
// reachable area, and measures the explored %, the distance driven and the SLAM pose error; the final
// map's alignment with the true walls is the simulator's measurement (/simulator/map_alignment).
#pragma once
#include <mutex>
#include <optional>
#include <string>

#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <tf2_ros/buffer.h>

#include "partial_map/exploration_metrics.h"

namespace partial_map {

class RunMeasurements {
 public:
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onGroundTruthPose(const nav_msgs::Odometry::ConstPtr& msg);
  nav_msgs::OccupancyGrid::ConstPtr map() const;
  unsigned long mapCount() const;
  bool mapAtLeast(std::uint64_t stamp_ns) const;    // the /map of a lockstep step is in
  bool truthAtLeast(const ros::Time& stamp) const;  // the ground-truth pose of a lockstep step is in

  // One call of the simulator's ground-truth service; true once the meters are set up.
  bool loadGroundTruth(const std::string& service);
  bool haveGroundTruth() const { return meter_.has_value(); }

  // Distance and explored % now (the explored % of the newest /map, computed once per map).
  RunMoment measure();
  // SLAM pose error at the newest ground-truth stamp (tf at that same stamp, waited for up to
  // `wait_s` wall s; skipped while the transform is not there).
  void sampleLocalization(const tf2_ros::Buffer& tf, const std::string& map_frame, const std::string& robot_frame,
                          double wait_s);
  std::optional<LocalizationErrorSummary> localization() const { return localization_.summary(); }
  // The newest map's walls against the true walls, measured by `service`
  // (explore_msgs/MeasureMapAlignment); none when the service is not there or fails, or nothing is mapped.
  std::optional<MapAlignment> mapAlignment(const std::string& service) const;

 private:
  mutable std::mutex mutex_;
  nav_msgs::OccupancyGrid::ConstPtr map_, pct_map_;
  unsigned long map_count_ = 0;
  nav_msgs::Odometry::ConstPtr last_truth_;
  ros::Time last_truth_stamp_;
  DistanceMeter distance_;
  double last_pct_ = 0.0;
  std::optional<ExploredAreaMeter> meter_;
  std::optional<Pose2> start_in_world_;
  LocalizationErrorStats localization_;
};

}  // namespace partial_map
