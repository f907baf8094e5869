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
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2/utils.h>
#include <tf2_msgs/TFMessage.h>

#include "grid_slam_params.h"
#include "slam_msg_conversions.h"
#include "stage_like_sim/geometry/rigid_fit.h"
#include "stage_like_sim/slam/grid_slam.h"
#include "stage_like_sim/slam/occupancy_export.h"
#include "stage_like_sim/world/distance_transform.h"
#include "stage_like_sim/world/world_loader.h"

namespace sls = stage_like_sim;
namespace slam = stage_like_sim::slam;

namespace {

struct Stamped {
  double t;
  sls::Pose2D pose;
};

// Ground truth at time t, linearly interpolated; false outside the recorded span.
bool truthAt(const std::vector<Stamped>& truth, double t, sls::Pose2D* out) {
  if (truth.empty() || t < truth.front().t || t > truth.back().t) return false;
  const auto it = std::lower_bound(truth.begin(), truth.end(), t, [](const Stamped& s, double v) { return s.t < v; });
  if (it == truth.begin()) {
    *out = it->pose;
    return true;
  }
  const Stamped& b = *it;
  const Stamped& a = *(it - 1);
  const double w = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
  out->x = a.pose.x + w * (b.pose.x - a.pose.x);
  out->y = a.pose.y + w * (b.pose.y - a.pose.y);
  out->yaw = sls::normalizeAngle(a.pose.yaw + w * sls::normalizeAngle(b.pose.yaw - a.pose.yaw));
  return true;
}

struct ErrorStats {
  std::size_t n = 0;
  double sum = 0.0, max = 0.0, sum_yaw = 0.0, max_yaw = 0.0;
  void add(const sls::Pose2D& estimate, const sls::Pose2D& truth) {
    const double e = std::hypot(estimate.x - truth.x, estimate.y - truth.y);
    const double ey = std::fabs(sls::normalizeAngle(estimate.yaw - truth.yaw));
    ++n;
    sum += e;
    sum_yaw += ey;
    max = std::max(max, e);
    max_yaw = std::max(max_yaw, ey);
  }
  std::string json() const {
    char buf[256];
    std::snprintf(buf, sizeof(buf), "{\"samples\": %zu, \"mean_m\": %.4f, \"max_m\": %.4f, \"mean_yaw_rad\": %.5f, "
                  "\"max_yaw_rad\": %.5f}", n, n ? sum / n : 0.0, max, n ? sum_yaw / n : 0.0, max_yaw);
    return buf;
  }
};

struct Alignment {
  std::size_t occupied = 0, within1 = 0, within2 = 0;
};

// Occupied map cells (map frame, start at `start` in the world) against the true obstacles; `fit` moves
// the map first (identity: the map as it is).
Alignment measureAlignment(const slam::OccupancyGridData& map, const sls::GridMap& truth, const sls::Pose2D& start,
                           const sls::Pose2D& fit = sls::Pose2D{}) {
  const sls::Pose2D map_to_world = compose(start, fit);
  Alignment a;
  const std::vector<float> d2 = sls::squaredDistanceTransform(truth.cells(), truth.width(), truth.height());
  const double one = map.resolution / truth.resolution() + 1e-6, two = 2.0 * one;
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      if (map.data[static_cast<std::size_t>(y) * map.width + x] < 100) continue;
      ++a.occupied;
      const sls::Point2D w = sls::transformPoint(
          map_to_world, {map.origin_x + (x + 0.5) * map.resolution, map.origin_y + (y + 0.5) * map.resolution});
      const int tx = truth.cellX(w.x), ty = truth.cellY(w.y);
      if (!truth.inside(tx, ty)) continue;
      const double d = std::sqrt(d2[truth.index(tx, ty)]);
      a.within1 += d <= one;
      a.within2 += d <= two;
    }
  return a;
}

// The affine map that best takes the estimated positions onto the true ones (least squares), as a
// check of what the error is made of: its singular values are the scale of the estimate along two
// axes (1.004 = 0.4 % too short), its residual the error left once scale, shear and the global
// rotation and offset are taken out, i.e. the map's internal inconsistency.
std::string affineFitJson(const std::vector<sls::Pose2D>& estimate, const std::vector<sls::Pose2D>& truth) {
  if (estimate.size() < 3) return "null";
  Eigen::MatrixXd X(estimate.size(), 3), T(estimate.size(), 2);
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    X.row(i) << estimate[i].x, estimate[i].y, 1.0;
    T.row(i) << truth[i].x, truth[i].y;
  }
  const Eigen::MatrixXd A = X.colPivHouseholderQr().solve(T);  // 3 x 2
  const Eigen::Matrix2d M = A.topRows<2>().transpose();
  const Eigen::Vector2d sv = Eigen::JacobiSVD<Eigen::Matrix2d>(M).singularValues();
  const Eigen::VectorXd residual = (X * A - T).rowwise().norm();
  char buf[200];
  std::snprintf(buf, sizeof(buf), "{\"scale_max\": %.5f, \"scale_min\": %.5f, \"residual_mean_m\": %.4f, "
                "\"residual_max_m\": %.4f}", sv(0), sv(1), residual.mean(), residual.maxCoeff());
  return buf;
}

std::string alignmentJson(const Alignment& a) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "{\"occupied_cells\": %zu, \"within_1_cell\": %.6g, \"within_2_cells\": %.6g}",
                a.occupied, a.occupied ? static_cast<double>(a.within1) / a.occupied : 0.0,
                a.occupied ? static_cast<double>(a.within2) / a.occupied : 0.0);
  return buf;
}

// The rigid transform that best takes the estimated positions onto the true ones: the rotation and
// offset of the whole estimate, and the error left without them.
std::string rigidFitJson(const sls::RigidFit& fit) {
  if (!fit.valid) return "null";
  char buf[200];
  std::snprintf(buf, sizeof(buf), "{\"x_m\": %.4f, \"y_m\": %.4f, \"yaw_rad\": %.5f, \"residual_mean_m\": %.4f, "
                "\"residual_max_m\": %.4f}", fit.transform.x, fit.transform.y, fit.transform.yaw, fit.residual_mean,
                fit.residual_max);
  return buf;
}

bool writeMap(const slam::OccupancyGridData& map, const std::string& prefix) {
  std::ofstream pgm(prefix + ".pgm", std::ios::binary);
  pgm << "P5\n" << map.width << " " << map.height << "\n255\n";
  for (int y = map.height - 1; y >= 0; --y)  // map_server: first row is the top
    for (int x = 0; x < map.width; ++x) {
      const int v = map.data[static_cast<std::size_t>(y) * map.width + x];
      pgm.put(static_cast<char>(v < 0 ? 205 : v >= 65 ? 0 : 254));
    }
  std::ofstream yaml(prefix + ".yaml");
  const std::string image = prefix.substr(prefix.find_last_of('/') + 1) + ".pgm";
  yaml << "image: " << image << "\nresolution: " << map.resolution << "\norigin: [" << map.origin_x << ", "
       << map.origin_y << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return pgm.good() && yaml.good();
}

// TUM RGB-D format ("stamp x y z qx qy qz qw"), which trajectory tools such as evo read.
void writeTum(std::ofstream& f, double stamp, const sls::Pose2D& p) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", stamp, p.x, p.y, std::sin(p.yaw / 2),
                std::cos(p.yaw / 2));
  f << buf;
}

bool parsePose(const std::string& text, sls::Pose2D* pose) {
  std::stringstream ss(text);
  char c1 = 0, c2 = 0;
  return static_cast<bool>(ss >> pose->x >> c1 >> pose->y >> c2 >> pose->yaw) && c1 == ',' && c2 == ',';
}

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
    if (!parsePose(start_text, &start)) {
      ROS_FATAL("slam_replay: ~start must be X,Y,YAW, got '%s'", start_text.c_str());
      return 2;
    }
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
  std::vector<Stamped> truth;
  for (const rosbag::MessageInstance& m : tf_view) {
    if (m.getTopic() == truth_topic) {
      const nav_msgs::Odometry::ConstPtr o = m.instantiate<nav_msgs::Odometry>();
      if (!o) continue;
      truth.push_back({o->header.stamp.toSec(),
                       {o->pose.pose.position.x, o->pose.pose.position.y, tf2::getYaw(o->pose.pose.orientation)}});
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
  std::sort(truth.begin(), truth.end(), [](const Stamped& a, const Stamped& b) { return a.t < b.t; });
  if (truth.empty()) ROS_WARN("slam_replay: no %s in the bag: no pose error", truth_topic.c_str());

  if (!have_start && !truth.empty()) start = truth.front().pose;  // the robot has not moved yet then
  const sls::Pose2D world_to_map = inverse(start);

  // Pass 2: the scans, in order.
  slam::GridSlam slam(params);
  ErrorStats online, odometry;
  long long scans = 0, no_odometry = 0;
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
        slam.setLaserPose(slam_msg_conversions::poseFromTransform(tf.lookupTransform(base_frame, msg->header.frame_id, ros::Time(0)).transform));
        have_laser = true;
      }
      odom = slam_msg_conversions::poseFromTransform(tf.lookupTransform(odom_frame, base_frame, msg->header.stamp).transform);
    } catch (const tf2::TransformException& e) {
      if (no_odometry++ == 0) ROS_WARN("slam_replay: dropping scans without odometry (first: %s)", e.what());
      continue;
    }
    const slam::SlamUpdate u =
        slam.addScan(slam_msg_conversions::laserScanFromMsg(*msg), odom, msg->header.stamp.toSec());
    sls::Pose2D t;
    if (u.processed && truthAt(truth, msg->header.stamp.toSec(), &t)) {
      const sls::Pose2D t_map = compose(world_to_map, t);
      online.add(slam.robotPose(odom), t_map);
      odometry.add(odom, t_map);
    }
    if (scans % 5000 == 0)
      ROS_INFO("slam_replay: %lld scans, %lld processed, %zu keyframes, %lld loops applied", scans,
               slam.processedScans(), slam.keyframes().size(), slam.loopStats().applied);
  }
  slam.waitForLoopClosure();
  const double wall = (ros::WallTime::now() - wall0).toSec();

  // The final trajectory: keyframes at their optimised poses (the integrated scan poses without
  // loop closure are not kept, so this is the online error then).
  ErrorStats final_trajectory;
  std::vector<sls::Pose2D> final_estimate, final_truth;
  const std::vector<sls::Pose2D>& poses = slam.graph().poses();
  std::ofstream tum_estimate, tum_truth;
  if (!trajectory_output.empty()) {
    tum_estimate.open(trajectory_output + "_estimate.tum");
    tum_truth.open(trajectory_output + "_truth.tum");
  }
  for (std::size_t i = 0; i < slam.keyframes().size() && i < poses.size(); ++i) {
    sls::Pose2D t;
    if (!truthAt(truth, slam.keyframes()[i]->stamp, &t)) continue;
    t = compose(world_to_map, t);
    final_trajectory.add(poses[i], t);
    final_estimate.push_back(poses[i]);
    final_truth.push_back(t);
    if (tum_estimate.is_open()) {
      writeTum(tum_estimate, slam.keyframes()[i]->stamp, poses[i]);
      writeTum(tum_truth, slam.keyframes()[i]->stamp, t);
    }
  }
  if (tum_estimate.is_open() && !(tum_estimate.good() && tum_truth.good()))
    ROS_ERROR("slam_replay: cannot write %s_{estimate,truth}.tum", trajectory_output.c_str());

  const slam::OccupancyGridData map = slam::exportOccupancy(slam.grid(), export_params);
  std::vector<sls::Point2D> estimate_xy, truth_xy;
  for (std::size_t i = 0; i < final_estimate.size(); ++i) {
    estimate_xy.push_back({final_estimate[i].x, final_estimate[i].y});
    truth_xy.push_back({final_truth[i].x, final_truth[i].y});
  }
  const sls::RigidFit rigid = sls::fitRigidTransform(estimate_xy, truth_xy);
  std::ostringstream json;
  json << "{\"bag\": \"" << bag_path << "\", \"scans\": " << scans << ", \"scans_without_odometry\": " << no_odometry
       << ", \"processed\": " << slam.processedScans() << ", \"matched\": " << slam.matchedScans()
       << ", \"wall_s\": " << wall << ", \"front_end_ms_mean\": "
       << (slam.processedScans() ? 1e3 * slam.totalSeconds() / slam.processedScans() : 0.0)
       << ",\n \"pose_error_online\": " << online.json() << ",\n \"pose_error_final_trajectory\": "
       << (final_trajectory.n ? final_trajectory.json() : std::string("null"))
       << ",\n \"final_trajectory_affine_fit\": " << affineFitJson(final_estimate, final_truth)
       << ",\n \"final_trajectory_rigid_fit\": " << rigidFitJson(rigid)
       << ",\n \"odometry_error\": " << odometry.json();
  if (params.loop.enabled) {
    const slam::LoopClosureStats& s = slam.loopStats();
    json << ",\n \"loop_closure\": {\"keyframes\": " << slam.keyframes().size() << ", \"attempts\": " << s.attempts
         << ", \"accepted\": " << s.accepted << ", \"applied\": " << s.applied << ", \"constraints_only\": "
         << s.constraints_only << ", \"unverified\": " << s.unverified << ", \"rejected_by_graph\": "
         << s.rejected_by_graph << ", \"disabled_edges\": " << s.disabled_edges << "}";
  }
  if (!truth_grid.cells().empty() && map.width > 0) {
    const Alignment a = measureAlignment(map, truth_grid, start);
    json << ",\n \"map_alignment\": " << alignmentJson(a);
    // The same after the rigid fit of the trajectory: the map's own consistency, without the
    // rotation and offset of the whole map that every SLAM fixes early in the run (its gauge).
    if (rigid.valid)
      json << ",\n \"map_alignment_after_rigid_fit\": "
           << alignmentJson(measureAlignment(map, truth_grid, start, rigid.transform));
  }
  json << "}\n";
  std::fputs(json.str().c_str(), stdout);
  if (!output.empty()) {
    std::ofstream f(output);
    f << json.str();
    if (!f.good()) ROS_ERROR("slam_replay: cannot write %s", output.c_str());
  }
  if (!map_output.empty() && map.width > 0 && !writeMap(map, map_output))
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
