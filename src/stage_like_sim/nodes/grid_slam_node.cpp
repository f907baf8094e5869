// grid_slam node: the gmapping stand-in (thesis §5.2.1). A thin adapter between
// ROS messages / tf and the ROS-free stage_like_sim::slam::GridSlam library:
//   in:  /scan (sensor_msgs/LaserScan), tf odom -> base_link, tf base_link -> <laser frame>
//   out: /map + /map_metadata (latched), tf map -> odom, service dynamic_map (nav_msgs/GetMap)
// Parameter names follow gmapping where a gmapping parameter means the same thing.
// With ~lockstep (sync:=true, doc/interfaces.md) it is a consumer of the simulator's steps (README "Lockstep"):
// every scan is integrated (or skipped by the motion gate) before the simulator moves on, and /map
// and map -> odom are published at steps fixed by the step stamps, not by timers.
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>

#include <malloc.h>
#include <memory>
#include <mutex>
#include <string>
#include <condition_variable>

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/GetMap.h>
#include <nav_msgs/MapMetaData.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include "grid_slam_params.h"
#include "lockstep_consumer.h"
#include "ros_conversions.h"
#include "stage_like_sim/lockstep/lockstep_barrier.h"
#include "stage_like_sim/slam/grid_slam.h"
#include "stage_like_sim/slam/occupancy_export.h"

namespace slam = stage_like_sim::slam;

namespace {

using ros_conversions::pose2DOf;

class GridSlamNode {
 public:
  GridSlamNode() : pnh_("~"), tf_listener_(tf_buffer_) {
    map_frame_ = pnh_.param<std::string>("map_frame", "map");
    odom_frame_ = pnh_.param<std::string>("odom_frame", "odom");
    base_frame_ = pnh_.param<std::string>("base_frame", "base_link");
    const double map_update_interval = grid_slam_params::positiveParam(pnh_, "map_update_interval", 1.0);
    transform_publish_period_ = pnh_.param("transform_publish_period", 0.05);
    tf_timeout_ = grid_slam_params::positiveParam(pnh_, "tf_timeout", 0.5);

    const slam::GridSlamParams p = grid_slam_params::readSlamParams(pnh_);
    export_ = grid_slam_params::readExportParams(pnh_);
    slam_.reset(new slam::GridSlam(p));

    lockstep_ = pnh_.param("lockstep", false);
    lockstep_input_timeout_ = grid_slam_params::positiveParam(pnh_, "lockstep_input_timeout", 10.0);

    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
    metadata_pub_ = nh_.advertise<nav_msgs::MapMetaData>("map_metadata", 1, true);
    map_service_ = nh_.advertiseService("dynamic_map", &GridSlamNode::onGetMap, this);
    if (lockstep_) {
      // The step handler integrates the scans (in step order); the callback only hands them over.
      map_schedule_.reset(new stage_like_sim::lockstep::PeriodicSchedule(map_update_interval));
      scan_sub_ = nh_.subscribe("scan", 20, &GridSlamNode::onLockstepScan, this);
      const std::string name = pnh_.param<std::string>("lockstep_name", ros::this_node::getName().substr(1));
      consumer_.reset(new lockstep_consumer::LockstepConsumer(
          nh_, name, [this](const explore_msgs::LockstepStep& s) { onStep(s); }));
      consumer_->joinWhenConnected(nh_, static_cast<unsigned>(pnh_.param("lockstep_tf_publishers", 2)),
                                   [this] { return scan_sub_.getNumPublishers() >= 1; }, 60.0);
      ROS_INFO("grid_slam: lockstep consumer '%s'", name.c_str());
    } else {
      scan_sub_ = nh_.subscribe("scan", 5, &GridSlamNode::onScan, this);
      map_timer_ = nh_.createTimer(ros::Duration(map_update_interval), &GridSlamNode::onMapTimer, this);
      if (transform_publish_period_ > 0.0)
        tf_timer_ = nh_.createTimer(ros::Duration(transform_publish_period_), &GridSlamNode::onTfTimer, this);
    }
    ROS_INFO("grid_slam: %s -> %s -> %s, resolution %.3f m, updates after %.2f m / %.2f rad, /map every %.2f s",
             map_frame_.c_str(), odom_frame_.c_str(), base_frame_.c_str(), p.resolution, p.linear_update,
             p.angular_update, map_update_interval);
  }

  // Cost summary (also the figures doc/grid_slam.md quotes), logged when the node stops.
  void logSummary() {
    std::lock_guard<std::mutex> lock(mutex_);
    logSummaryLocked();
  }

 private:
  void logSummaryLocked() {
    const long long n = slam_->processedScans();
    ROS_INFO("grid_slam: %lld scans received, %lld dropped before reaching the node, %lld processed, "
             "%lld matched; %.2f ms mean, %.2f ms max per processed scan",
             slam_->receivedScans(), dropped_scans_.load(), n, slam_->matchedScans(),
             n > 0 ? 1e3 * slam_->totalSeconds() / n : 0.0, 1e3 * slam_->maxSeconds());
    if (slam_->params().loop.enabled) {
      const slam::LoopClosureStats& s = slam_->loopStats();
      ROS_INFO("grid_slam: loop closure: %zu keyframes (%lld scans thinned, %lld keyframes and %lld confirming constraints taken out of the graph), %lld tried, %lld accepted (%lld applied, %lld constraint "
               "only, %lld awaiting verification, %lld rejected by the graph, %lld earlier switched off); worker "
               "%.1f s detect, %.1f s optimise (max %.2f), %.1f s re-render (max %.2f); swap-in max %.1f ms",
               slam_->keyframes().size(), s.thinned_scans, s.removed_keyframes, s.dropped_confirming, s.attempts, s.accepted, s.applied, s.constraints_only, s.unverified,
               s.rejected_by_graph, s.disabled_edges, s.detect_seconds, s.optimise_seconds, s.optimise_max,
               s.render_seconds, s.render_max, 1e3 * s.apply_max);
      std::size_t scans = 0, range_bytes = 0;
      for (const slam::KeyframePtr& k : slam_->keyframes())
        if (k->scan) {
          ++scans;
          range_bytes += k->scan->ranges.capacity() * sizeof(float);
        }
      // glibc keeps the pages the loop worker freed (snapshots, submaps: each attempt allocates and frees
      // them, often in another thread's arena); handing them back once a simulated minute makes the
      // node's RSS what the map, the scans and the graph hold (the soak measures it, doc/grid_slam.md).
      malloc_trim(0);
      const struct mallinfo2 heap = mallinfo2();
      ROS_INFO("grid_slam: %zu scans held (%.1f MB of ranges); heap %.1f MB in use, %.1f MB free in the allocator",
               scans, range_bytes / 1e6, heap.uordblks / 1e6, heap.fordblks / 1e6);
    }
    std::fflush(stdout);
  }

  void logLoopEventsLocked() {
    for (const slam::LoopEvent& e : slam_->takeLoopEvents()) {
      if (e.applied)
        ROS_INFO("grid_slam: loop closed: keyframe %d to %d, score %.2f (next %.2f), %d points, correction "
                 "(%.2f, %.2f, %.3f), optimise %.2f s, re-render %.2f s", e.query, e.anchor, e.score,
                 e.second_score, e.points, e.correction.x, e.correction.y, e.correction.yaw, e.optimise_seconds,
                 e.render_seconds);
      else if (e.rejected_by_graph)
        ROS_WARN("grid_slam: loop keyframe %d to %d (score %.2f, correction %.2f, %.2f, %.3f) rejected by the "
                 "pose graph as an outlier", e.query, e.anchor, e.score, e.correction.x, e.correction.y,
                 e.correction.yaw);
      else
        ROS_DEBUG("grid_slam: loop attempt keyframe %d to %d: %s, score %.2f (next %.2f), %d points, "
                  "constraint %.2f, correction (%.2f, %.2f, %.3f)", e.query, e.anchor,
                  e.constraint_only ? "agrees with the map" : e.unverified ? "awaiting verification"
                                                            : e.ambiguous ? "ambiguous" : "rejected",
                  e.score, e.second_score, e.points, e.translation_constraint, e.correction.x, e.correction.y,
                  e.correction.yaw);
    }
  }

  // The laser's mounting on the robot; static, so looked up once per frame id.
  bool laserPose(const std::string& frame, stage_like_sim::Pose2D* pose) {
    const auto it = laser_poses_.find(frame);
    if (it != laser_poses_.end()) {
      *pose = it->second;
      return true;
    }
    try {
      // tf2's timeout sleeps in simulated time, which stands still in lockstep until we answer.
      if (lockstep_)
        lockstep_consumer::waitForTransform(tf_buffer_, base_frame_, frame, ros::Time(0), lockstep_input_timeout_, nullptr);
      const auto t = tf_buffer_.lookupTransform(base_frame_, frame, ros::Time(0),
                                                ros::Duration(lockstep_ ? 0.0 : tf_timeout_));
      *pose = pose2DOf(t.transform);
      laser_poses_[frame] = *pose;
      return true;
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(5.0, "grid_slam: no transform %s -> %s yet (%s); dropping scans", base_frame_.c_str(),
                        frame.c_str(), e.what());
      return false;
    }
  }

  void countSeqGap(const sensor_msgs::LaserScan& msg) {
    if (have_seq_ && msg.header.seq > last_seq_ + 1) dropped_scans_ += msg.header.seq - last_seq_ - 1;
    last_seq_ = msg.header.seq;
    have_seq_ = true;
  }

  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    countSeqGap(*msg);
    processScan(msg);
  }

  // Lockstep: keep the scan for the step with its stamp (onStep, which counts the ones that never
  // come, so the /scan sequence is not counted as well).
  void onLockstepScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(scans_mutex_);
    scans_[msg->header.stamp] = msg;
    scans_cv_.notify_all();
  }

  // One step of the simulator (README "Lockstep"): its scan integrated (or skipped by the motion
  // gate), /map when due, map -> odom at the step's stamp (what the planner and the navigator look
  // up at that stamp), then the answer with the newest map's stamp and the scans lost so far.
  void onStep(const explore_msgs::LockstepStep& step) {
    const ros::Time t = step.stamp;
    if (!lockstep_consumer::waitForClock(t, lockstep_input_timeout_))
      ROS_ERROR("grid_slam: /clock did not reach the step at %.3f s within %.0f s", t.toSec(), lockstep_input_timeout_);
    if (step.scan) {
      sensor_msgs::LaserScan::ConstPtr scan;
      {
        std::unique_lock<std::mutex> lock(scans_mutex_);
        scans_cv_.wait_for(lock, std::chrono::duration<double>(lockstep_input_timeout_),
                           [&] { return scans_.count(t) > 0 || !ros::ok(); });
        const auto it = scans_.find(t);
        if (it != scans_.end()) scan = it->second;
        scans_.erase(scans_.begin(), scans_.upper_bound(t));
      }
      if (scan) {
        processScan(scan);
      } else {
        std::lock_guard<std::mutex> lock(mutex_);
        ++dropped_scans_;
        ROS_ERROR("grid_slam: the scan of the step at %.3f s did not arrive within %.0f s (%lld dropped)", t.toSec(),
                  lockstep_input_timeout_, dropped_scans_.load());
      }
    }
    std::uint64_t map_stamp = 0;
    long long dropped = 0;
    stage_like_sim::Pose2D m2o;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (map_schedule_->due(static_cast<stage_like_sim::lockstep::Stamp>(t.toNSec())) &&
          slam_->mapVersion() != published_version_ && first_map_published_)
        publishMapLocked();
      if (t >= next_summary_) {  // once a simulated minute: what SLAM costs so far
        if (!next_summary_.isZero()) logSummaryLocked();
        next_summary_ = t + ros::Duration(60.0);
      }
      map_stamp = last_map_stamp_.toNSec();
      dropped = dropped_scans_;
      m2o = slam_->mapToOdom();
    }
    publishMapToOdom(m2o, t);
    // Needs only the steps with a scan (always released), so it asks for no other.
    consumer_->done(t, {{"map_stamp", map_stamp},
                        {"scans_dropped", static_cast<std::uint64_t>(dropped)},
                        {stage_like_sim::lockstep::LockstepBarrier::kNextKey, ~std::uint64_t{0}}});
  }

  void processScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    if (msg->ranges.empty() || !(msg->range_max > 0.0f) || !std::isfinite(msg->angle_increment)) {
      ROS_WARN_THROTTLE(5.0, "grid_slam: ignoring a malformed scan (%zu ranges, range_max %f)",
                        msg->ranges.size(), msg->range_max);
      if (lockstep_) ++dropped_scans_;
      return;
    }
    stage_like_sim::Pose2D laser;
    if (!laserPose(msg->header.frame_id, &laser)) {
      if (lockstep_) ++dropped_scans_;
      return;
    }
    geometry_msgs::TransformStamped odom_tf;
    try {
      // Lockstep: the simulator's odometry of this very step is on its way; waiting only tf_timeout for
      // it would drop the scan on a loaded machine.
      if (lockstep_)
        lockstep_consumer::waitForTransform(tf_buffer_, odom_frame_, base_frame_, msg->header.stamp,
                                            lockstep_input_timeout_, nullptr);
      odom_tf = tf_buffer_.lookupTransform(odom_frame_, base_frame_, msg->header.stamp,
                                           ros::Duration(lockstep_ ? 0.0 : tf_timeout_));
    } catch (const tf2::TransformException& e) {
      if (lockstep_) ++dropped_scans_;  // announced by the simulator, never integrated
      ROS_WARN_THROTTLE(5.0, "grid_slam: no odometry %s -> %s at the scan time (%s); dropping the scan",
                        odom_frame_.c_str(), base_frame_.c_str(), e.what());
      return;
    }

    const slam::LaserScan2D scan = ros_conversions::laserScanFromMsg(*msg);

    std::lock_guard<std::mutex> lock(mutex_);
    slam_->setLaserPose(laser);
    const slam::SlamUpdate u = slam_->addScan(scan, pose2DOf(odom_tf.transform), msg->header.stamp.toSec());
    logLoopEventsLocked();
    if (!u.processed) return;
    if (slam_->processedScans() > 1 && !u.matched)
      ROS_DEBUG("grid_slam: scan match rejected (score %.2f, %d points); keeping odometry", u.match.score,
                u.match.points);
    if (!first_map_published_) {  // do not make consumers wait a full interval for the first map
      publishMapLocked();
      first_map_published_ = true;
    }
  }

  void onTfTimer(const ros::TimerEvent&) {
    stage_like_sim::Pose2D m2o;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      m2o = slam_->mapToOdom();
    }
    // Future-dated by one period, as gmapping does, so lookups at "now" never need to extrapolate.
    publishMapToOdom(m2o, ros::Time::now() + ros::Duration(transform_publish_period_));
  }

  void publishMapToOdom(const stage_like_sim::Pose2D& m2o, const ros::Time& stamp) {
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    // Under a fast /clock two timer events can see the same time; tf2 rejects repeated stamps.
    if (t.header.stamp <= last_tf_stamp_) return;
    last_tf_stamp_ = t.header.stamp;
    t.header.frame_id = map_frame_;
    t.child_frame_id = odom_frame_;
    t.transform = ros_conversions::transformMsg(m2o);
    tf_broadcaster_.sendTransform(t);
  }

  void onMapTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (slam_->mapVersion() != published_version_) publishMapLocked();
    const ros::Time now = ros::Time::now();
    if (now >= next_summary_) {  // once a simulated minute: what SLAM costs so far
      if (!next_summary_.isZero()) logSummaryLocked();
      next_summary_ = now + ros::Duration(60.0);
    }
  }

  void fillMapLocked(nav_msgs::OccupancyGrid* msg) {
    const slam::OccupancyGridData d = slam::exportOccupancy(slam_->grid(), export_);
    msg->header.stamp = ros::Time::now();
    msg->header.frame_id = map_frame_;
    msg->info.map_load_time = msg->header.stamp;
    msg->info.resolution = static_cast<float>(d.resolution);
    msg->info.width = static_cast<unsigned>(d.width);
    msg->info.height = static_cast<unsigned>(d.height);
    msg->info.origin.position.x = d.origin_x;
    msg->info.origin.position.y = d.origin_y;
    msg->info.origin.orientation.w = 1.0;
    msg->data = d.data;
  }

  void publishMapLocked() {
    nav_msgs::OccupancyGrid msg;
    fillMapLocked(&msg);
    published_version_ = slam_->mapVersion();
    last_map_stamp_ = msg.header.stamp;
    map_pub_.publish(msg);
    metadata_pub_.publish(msg.info);
  }

  bool onGetMap(nav_msgs::GetMap::Request&, nav_msgs::GetMap::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!slam_->grid().hasKnownCells()) return false;  // like gmapping: no map yet
    fillMapLocked(&res.map);
    return true;
  }

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Publisher map_pub_, metadata_pub_;
  ros::ServiceServer map_service_;
  ros::Subscriber scan_sub_;
  ros::Timer map_timer_, tf_timer_;

  std::string map_frame_, odom_frame_, base_frame_;
  double transform_publish_period_ = 0.05;
  double tf_timeout_ = 0.5;
  slam::ExportParams export_;
  std::unique_ptr<slam::GridSlam> slam_;
  std::map<std::string, stage_like_sim::Pose2D> laser_poses_;
  std::mutex mutex_;
  std::uint64_t published_version_ = 0;
  ros::Time last_tf_stamp_;
  ros::Time next_summary_;
  bool first_map_published_ = false;
  bool have_seq_ = false;
  std::uint32_t last_seq_ = 0;
  std::atomic<long long> dropped_scans_{0};  // the scan callback and the step handler both count
  ros::Time last_map_stamp_;

  // Lockstep (README "Lockstep").
  bool lockstep_ = false;
  double lockstep_input_timeout_ = 10.0;
  std::unique_ptr<stage_like_sim::lockstep::PeriodicSchedule> map_schedule_;
  std::mutex scans_mutex_;
  std::condition_variable scans_cv_;
  std::map<ros::Time, sensor_msgs::LaserScan::ConstPtr> scans_;
  std::unique_ptr<lockstep_consumer::LockstepConsumer> consumer_;  // last: its thread stops first
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "grid_slam");
  GridSlamNode node;
  ros::spin();
  node.logSummary();
  return 0;
}
