// slam_replay: runs grid_slam offline over a recorded bag, as fast as the CPU allows, and measures
// it against the bag's ground truth. For SLAM work: a whole env03 exploration (~16 000 processed
// scans) replays in a few minutes instead of a 15-minute live run, and the result does not depend
// on the machine's load, because loop closure runs inline (~loop_synchronous) instead of on the
// worker thread. Reads the grid_slam node's ~parameters (grid_slam_params.h), so a replay with the
// same parameters runs the same SLAM.
//   in:  ~bag with /scan, /tf (odom -> base_link), /tf_static (base_link -> laser) and
//        /base_pose_ground_truth (world frame), e.g. from `roslaunch explore.launch record:=true`
//   out: a JSON report on stdout and in ~output; the final map as ~map_output.pgm/.yaml (map_server);
//        the final keyframe trajectory and the ground truth at the same stamps as
//        ~trajectory_output_{estimate,truth}.tum (TUM format, e.g. for evo_ape)
// The pose error is measured at every processed scan (the online estimate, as evaluate_slam does)
// and over the final keyframe trajectory (after every loop closure); map alignment is the share of
// occupied map cells within one map cell of a true wall, as in evaluate_slam and the navigator.
// This node only reads the bag and runs the SLAM; the measuring, the report and the output files
// are the ROS-free stage_like_sim_slam_evaluation library (include/stage_like_sim/slam_evaluation/).
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include "grid_slam_params.h"
#include "ros_conversions.h"
#include "stage_like_sim/slam/grid_slam.h"
#include "stage_like_sim/slam/occupancy_export.h"
#include "stage_like_sim/slam_evaluation/output_files.h"
#include "stage_like_sim/slam_evaluation/replay_report.h"
#include "stage_like_sim/world/pose_text.h"
#include "stage_like_sim/world/world_loader.h"

namespace sls = stage_like_sim;
namespace slam = stage_like_sim::slam;
namespace eval = stage_like_sim::slam_evaluation;

namespace {

int run(ros::NodeHandle& pnh) {
  const std::string bag_path = pnh.param<std::string>("bag", "");
  const std::string world_path = pnh.param<std::string>("world", "");
  const std::string start_text = pnh.param<std::string>("start", "");
  const std::string output = pnh.param<std::string>("output", "");
  const std::string map_output = pnh.param<std::string>("map_output", "");
  const std::string trajectory_output = pnh.param<std::string>("trajectory_output", "");
  const std::string scan_topic = pnh.param<std::string>("scan_topic", "/scan");
  const std::string truth_topic = pnh.param<std::string>("ground_truth_topic", "/base_pose_ground_truth");
  const std::string odom_frame = pnh.param<std::string>("odom_frame", "odom");
  const std::string base_frame = pnh.param<std::string>("base_frame", "base_link");
  const double truth_resolution = grid_slam_params::positiveParam(pnh, "truth_resolution", 0.1);
  if (bag_path.empty()) {
    ROS_FATAL("slam_replay: ~bag is required (a bag with %s, /tf, /tf_static and %s)", scan_topic.c_str(),
              truth_topic.c_str());
    return 2;
  }
  slam::GridSlamParams params = grid_slam_params::readSlamParams(pnh);
  params.loop.async = !pnh.param("loop_synchronous", true);
  const slam::ExportParams export_params = grid_slam_params::readExportParams(pnh);

  // The map frame starts at the robot's start pose in the world. Checked before the bag is read,
  // which takes a minute for a whole exploration.
  sls::Pose2D start;
  sls::GridMap truth_grid;
  bool have_start = false;
  if (!world_path.empty()) {
    try {
      sls::WorldLoadOptions options;
      options.resolution = truth_resolution;
      sls::LoadedWorld world = sls::loadWorld(world_path, options);
      truth_grid = std::move(world.grid);
      start = world.start;
      have_start = true;
    } catch (const std::exception& e) {
      ROS_FATAL("slam_replay: cannot load ~world %s: %s", world_path.c_str(), e.what());
      return 2;
    }
  }
  if (!start_text.empty()) {
    std::optional<sls::Pose2D> given;
    try {
      given = sls::parsePoseText(start_text);
    } catch (const std::invalid_argument&) {
    }
    if (!given) {
      ROS_FATAL("slam_replay: ~start must be X,Y,YAW, got '%s'", start_text.c_str());
      return 2;
    }
    start = *given;
    have_start = true;
  }

  rosbag::Bag bag;
  try {
    bag.open(bag_path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    ROS_FATAL("slam_replay: cannot open %s: %s (a recording cut short, e.g. a .bag.active file, can be "
              "repaired with `rosbag reindex`)", bag_path.c_str(), e.what());
    return 2;
  }

  // Pass 1: every transform and the ground truth, so a scan can look up odometry at its own stamp
  // whatever the message order in the bag.
  rosbag::View tf_view(bag, rosbag::TopicQuery(std::vector<std::string>{"/tf", "/tf_static", truth_topic}));
  const double span = (tf_view.getEndTime() - tf_view.getBeginTime()).toSec();
  tf2::BufferCore tf(ros::Duration(span + 60.0));
  std::vector<eval::StampedPose> truth;
  for (const rosbag::MessageInstance& m : tf_view) {
    if (m.getTopic() == truth_topic) {
      const nav_msgs::Odometry::ConstPtr o = m.instantiate<nav_msgs::Odometry>();
      if (!o) continue;
      truth.push_back({o->header.stamp.toSec(), ros_conversions::pose2DOf(o->pose.pose)});
      continue;
    }
    const tf2_msgs::TFMessage::ConstPtr msg = m.instantiate<tf2_msgs::TFMessage>();
    if (!msg) continue;
    const bool is_static = m.getTopic() == "/tf_static";
    for (const geometry_msgs::TransformStamped& t : msg->transforms) {
      if (t.child_frame_id == odom_frame) continue;  // the recorded SLAM's map -> odom: not an input
      tf.setTransform(t, "bag", is_static);
    }
  }
  eval::sortByStamp(&truth);
  if (truth.empty()) ROS_WARN("slam_replay: no %s in the bag: no pose error", truth_topic.c_str());

  if (!have_start && !truth.empty()) start = truth.front().pose;  // the robot has not moved yet then
  const sls::Pose2D world_to_map = inverse(start);

  // Pass 2: the scans, in order.
  slam::GridSlam slam(params);
  eval::ReplayRun replay;
  replay.bag = bag_path;
  long long& scans = replay.scans;
  long long& no_odometry = replay.scans_without_odometry;
  bool have_laser = false;
  const ros::WallTime wall0 = ros::WallTime::now();
  rosbag::View scan_view(bag, rosbag::TopicQuery(scan_topic));
  for (const rosbag::MessageInstance& m : scan_view) {
    const sensor_msgs::LaserScan::ConstPtr msg = m.instantiate<sensor_msgs::LaserScan>();
    if (!msg || msg->ranges.empty() || !(msg->range_max > 0.0f)) continue;
    ++scans;
    sls::Pose2D odom;
    try {
      if (!have_laser) {
        slam.setLaserPose(ros_conversions::pose2DOf(tf.lookupTransform(base_frame, msg->header.frame_id, ros::Time(0)).transform));
        have_laser = true;
      }
      odom = ros_conversions::pose2DOf(tf.lookupTransform(odom_frame, base_frame, msg->header.stamp).transform);
    } catch (const tf2::TransformException& e) {
      if (no_odometry++ == 0) ROS_WARN("slam_replay: dropping scans without odometry (first: %s)", e.what());
      continue;
    }
    const slam::SlamUpdate u =
        slam.addScan(ros_conversions::laserScanFromMsg(*msg), odom, msg->header.stamp.toSec());
    sls::Pose2D t;
    if (u.processed && eval::truthAt(truth, msg->header.stamp.toSec(), &t)) {
      const sls::Pose2D t_map = compose(world_to_map, t);
      replay.online.add(slam.robotPose(odom), t_map);
      replay.odometry.add(odom, t_map);
    }
    if (scans % 5000 == 0)
      ROS_INFO("slam_replay: %lld scans, %lld processed, %zu keyframes, %lld loops applied", scans,
               slam.processedScans(), slam.keyframes().size(), slam.loopStats().applied);
  }
  slam.waitForLoopClosure();
  replay.wall_s = (ros::WallTime::now() - wall0).toSec();
  replay.processed = slam.processedScans();
  replay.matched = slam.matchedScans();
  replay.front_end_ms_mean = slam.processedScans() ? 1e3 * slam.totalSeconds() / slam.processedScans() : 0.0;
  if (params.loop.enabled) replay.loop = slam.loopStats();
  replay.keyframes = slam.keyframes().size();

  // The final trajectory: keyframes at their optimised poses (the integrated scan poses without
  // loop closure are not kept, so this is the online error then).
  std::vector<double> keyframe_stamps;
  for (const auto& k : slam.keyframes()) keyframe_stamps.push_back(k->stamp);
  replay.final_trajectory = eval::matchKeyframes(keyframe_stamps, slam.graph().poses(), truth, world_to_map);
  if (!trajectory_output.empty()) {
    std::ofstream tum_estimate(trajectory_output + "_estimate.tum"), tum_truth(trajectory_output + "_truth.tum");
    const eval::FinalTrajectory& f = replay.final_trajectory;
    for (std::size_t i = 0; i < f.stamps.size(); ++i) {
      tum_estimate << eval::tumLine(f.stamps[i], f.estimate[i]);
      tum_truth << eval::tumLine(f.stamps[i], f.truth[i]);
    }
    if (!(tum_estimate.good() && tum_truth.good()))
      ROS_ERROR("slam_replay: cannot write %s_{estimate,truth}.tum", trajectory_output.c_str());
  }

  const slam::OccupancyGridData map = slam::exportOccupancy(slam.grid(), export_params);
  const std::string json = eval::replayReportJson(replay, map, truth_grid.cells().empty() ? nullptr : &truth_grid, start);
  std::fputs(json.c_str(), stdout);
  if (!output.empty()) {
    std::ofstream f(output);
    f << json;
    if (!f.good()) ROS_ERROR("slam_replay: cannot write %s", output.c_str());
  }
  if (!map_output.empty() && map.width > 0 && !eval::writeMapServerMap(map, map_output))
    ROS_ERROR("slam_replay: cannot write %s.pgm/.yaml", map_output.c_str());
  return scans > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "slam_replay", ros::init_options::AnonymousName);
  ros::NodeHandle pnh("~");
  try {
    return run(pnh);
  } catch (const rosbag::BagException& e) {  // a truncated or corrupt bag, found while reading it
    ROS_FATAL("slam_replay: cannot read the bag: %s", e.what());
    return 2;
  }
}
