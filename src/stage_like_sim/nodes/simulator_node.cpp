// ROS adapter for the stage_like_sim simulation (the Stage stand-in, thesis §5.1.2):
// parameters (simulator_params.h) -> SimulationConfig, /cmd_vel, the lockstep answers and the services in, /clock and the
// sensor messages out. When a step runs and what it publishes (the real-time factor, pauses and, with
// ~lockstep, what sync:=true means, every consumer's answer for the previous step: doc/lockstep.md)
// is decided by the ROS-free SimulationStepper; this file only translates messages.
// All algorithms live in the stage_like_sim_world and stage_like_sim_lockstep libraries.
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Bool.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <explore_msgs/GetGroundTruth.h>
#include <explore_msgs/LockstepDone.h>
#include <explore_msgs/LockstepStep.h>
#include <explore_msgs/MeasureMapAlignment.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <future>
#include <map>
#include <mutex>
#include <string>

#include "ros_conversions.h"
#include "simulator_params.h"
#include "stage_like_sim/slam_evaluation/map_alignment.h"
#include "stage_like_sim/world/ground_truth_raster.h"
#include "stage_like_sim/world/simulation.h"
#include "stage_like_sim/world/simulation_stepper.h"

namespace sls = stage_like_sim;

namespace {

nav_msgs::OccupancyGrid groundTruthMsg(const sls::GroundTruthRaster& r) {
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = "world";
  m.info.resolution = static_cast<float>(r.resolution);
  m.info.width = static_cast<unsigned>(r.width);
  m.info.height = static_cast<unsigned>(r.height);
  m.info.origin.position.x = r.origin.x;
  m.info.origin.position.y = r.origin.y;
  m.info.origin.orientation.w = 1.0;
  m.data = r.data;
  return m;
}

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// /odom (frame odom) and /base_pose_ground_truth (frame world); the twist is the wheel velocities, as
// Stage reports them.
nav_msgs::Odometry odometryMsg(const ros::Time& stamp, const char* frame, const sls::Pose2D& pose, double v, double w) {
  nav_msgs::Odometry o;
  o.header.stamp = stamp;
  o.header.frame_id = frame;
  o.child_frame_id = "base_link";
  o.pose.pose = ros_conversions::poseMsg(pose);
  o.twist.twist.linear.x = v;
  o.twist.twist.angular.z = w;
  return o;
}

explore_msgs::LockstepStep stepMsg(const sls::StepRelease& r) {
  explore_msgs::LockstepStep m;
  m.stamp = ros::Time(r.t);
  m.stage = static_cast<std::uint8_t>(r.stage);
  m.consumers = r.consumers;
  m.scan = r.scan;
  m.odom = r.odom;
  m.timeouts = r.timeouts;
  for (const auto& a : r.done) {
    explore_msgs::LockstepDone d;
    d.consumer = a.name;
    d.stamp.fromNSec(a.stamp < 0 ? 0 : static_cast<std::uint64_t>(a.stamp));
    for (const auto& kv : a.counters) {
      d.keys.push_back(kv.first);
      d.values.push_back(kv.second);
    }
    m.done.push_back(d);
  }
  return m;
}

// What the stepper's actions publish: a step's /clock and sensor messages, a stage's release.
class Outputs {
 public:
  Outputs(ros::NodeHandle& nh, const sls::SimulationConfig& cfg, const sls::StepperParams& p)
      // Latched in lockstep: a node that subscribes while the clock stands at a step still learns the time.
      : clock_(nh.advertise<rosgraph_msgs::Clock>("/clock", 10, p.lockstep)),
        scan_(nh.advertise<sensor_msgs::LaserScan>("/scan", 10)),
        odom_(nh.advertise<nav_msgs::Odometry>("/odom", 20)),
        gt_(nh.advertise<nav_msgs::Odometry>("/base_pose_ground_truth", 20)),
        stall_(nh.advertise<std_msgs::Bool>("/stall", 20)) {
    scan_msg_.header.frame_id = "base_laser";
    scan_msg_.angle_min = static_cast<float>(cfg.laser.angleMin());
    scan_msg_.angle_max = static_cast<float>(-cfg.laser.angleMin());
    scan_msg_.angle_increment = static_cast<float>(cfg.laser.angleIncrement());
    scan_msg_.time_increment = 0.0f;
    scan_msg_.scan_time = static_cast<float>(1.0 / cfg.laser_rate);
    scan_msg_.range_min = static_cast<float>(cfg.laser.range_min);
    scan_msg_.range_max = static_cast<float>(cfg.laser.range_max);
    if (!p.lockstep) return;
    // Latched, so a consumer that subscribes late still gets the step it is waited for. Consumers that
    // joined with own_step_topic get their stage on /simulator/step/<name> only (doc/lockstep.md).
    step_ = nh.advertise<explore_msgs::LockstepStep>("/simulator/step", 10, true);
    for (const auto& c : p.consumers)
      own_step_[c.first] = nh.advertise<explore_msgs::LockstepStep>("/simulator/step/" + c.first, 10, true);
  }

  // /clock first, then the sensor messages, all stamped with the step's time.
  void step(sls::StepOutputs& s) {
    const ros::Time stamp(s.t);
    if (s.clock) {
      rosgraph_msgs::Clock c;
      c.clock = stamp;
      clock_.publish(c);
    }
    if (!s.data) return;
    if (s.ev.odom) {
      const nav_msgs::Odometry o = odometryMsg(stamp, "odom", s.odom, s.v, s.w);
      odom_.publish(o);
      geometry_msgs::TransformStamped tf;
      tf.header = o.header;
      tf.child_frame_id = "base_link";
      tf.transform = ros_conversions::transformMsg(s.odom);
      tf_.sendTransform(tf);
      gt_.publish(odometryMsg(stamp, "world", s.truth, s.v, s.w));
      std_msgs::Bool b;
      b.data = s.stall;
      stall_.publish(b);
    }
    if (s.ev.scan) {
      scan_msg_.header.stamp = stamp;
      scan_msg_.ranges = std::move(s.ranges);
      scan_.publish(scan_msg_);
    }
  }

  void release(const sls::StepRelease& r) {
    const explore_msgs::LockstepStep m = stepMsg(r);
    for (const auto& c : r.own_topic) own_step_[c].publish(m);
    if (r.shared) step_.publish(m);
  }

 private:
  ros::Publisher clock_, scan_, odom_, gt_, stall_, step_;
  std::map<std::string, ros::Publisher> own_step_;
  tf2_ros::TransformBroadcaster tf_;
  sensor_msgs::LaserScan scan_msg_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "simulator");
  ros::NodeHandle nh, pnh("~");

  simulator_params::SimulatorSetup setup;
  if (const int status = simulator_params::readSetup(pnh, setup)) return status;
  const std::string& world_path = setup.world_path;
  const sls::LoadedWorld& world = setup.world;
  const sls::SimulationConfig& cfg = setup.config;
  const bool lockstep = setup.stepper.lockstep;
  const double gt_res = setup.ground_truth_resolution;

  sls::Simulation sim(world.grid, world.start, cfg);
  ROS_INFO("simulator: world %s: grid %d x %d at %.3f m, start (%.2f, %.2f, %.1f deg)", world_path.c_str(),
           sim.grid().width(), sim.grid().height(), sim.grid().resolution(), world.start.x, world.start.y,
           world.start.yaw * 180 / M_PI);
  // The ground truth (a flood fill and a distance transform over the whole grid) is
  // computed in the background so the simulation starts at once; the services wait
  // for it. Only this task calls sim.reachable(), which reads the immutable grid.
  struct GroundTruth {
    explore_msgs::GetGroundTruth::Response served;
    sls::GridMap walls;  // the served grid's obstacle cells, what /simulator/map_alignment measures against
  };
  std::shared_future<GroundTruth> gt_future = std::async(std::launch::async, [&sim, &world, gt_res]() {
                                                const auto& reach = sim.reachable();
                                                const sls::GroundTruthRaster raster =
                                                    sls::groundTruthRaster(sim.grid(), reach, gt_res);
                                                GroundTruth g;
                                                g.served.reachable = groundTruthMsg(raster);
                                                g.served.start_pose = ros_conversions::poseMsg(world.start);
                                                g.served.reachable_area_m2 = reach.area_m2;
                                                g.walls = sls::obstacleGrid(raster);
                                                ROS_INFO("simulator: reachable free area %.2f m^2", reach.area_m2);
                                                return g;
                                              }).share();

  sls::SimulationStepper stepper(sim, setup.stepper);
  // Everything the spinner threads and the loop below share is the stepper (and sim through it): one
  // mutex, held by the loop while it steps and publishes; the loop waits on cv for the next event.
  std::mutex mtx;
  std::condition_variable cv;

  Outputs outputs(nh, cfg, setup.stepper);
  ros::Publisher start_pub = nh.advertise<geometry_msgs::PoseStamped>("/simulator/start_pose", 1, true);
  tf2_ros::StaticTransformBroadcaster static_tf;

  ros::Subscriber cmd_sub = nh.subscribe<geometry_msgs::Twist>("/cmd_vel", 10, [&](const geometry_msgs::TwistConstPtr& m) {
    std::lock_guard<std::mutex> lock(mtx);
    if (!stepper.onCommand(m->linear.x, m->angular.z))
      ROS_WARN_THROTTLE(5.0, "simulator: ignoring a non-finite /cmd_vel");
    cv.notify_all();
  });
  ros::Subscriber done_sub;
  if (lockstep) {
    done_sub = nh.subscribe<explore_msgs::LockstepDone>(
        "/simulator/step_done", 100, [&](const explore_msgs::LockstepDone::ConstPtr& m) {
          sls::lockstep::Counters c;
          for (std::size_t i = 0; i < m->keys.size() && i < m->values.size(); ++i) c[m->keys[i]] = m->values[i];
          std::lock_guard<std::mutex> lock(mtx);
          const auto a = stepper.onDone(m->consumer, static_cast<sls::lockstep::Stamp>(m->stamp.toNSec()), c);
          if (a == sls::SimulationStepper::Answer::kUnknownConsumer)
            ROS_WARN_THROTTLE(30.0, "simulator: lockstep answer from '%s', which is not in ~lockstep_consumers",
                              m->consumer.c_str());
          else if (a == sls::SimulationStepper::Answer::kRejoined)
            ROS_WARN("simulator: lockstep consumer '%s' answers again; waiting for it from now on", m->consumer.c_str());
          cv.notify_all();
        });
  }
  ros::ServiceServer pause_srv = nh.advertiseService<std_srvs::Empty::Request, std_srvs::Empty::Response>(
      "/simulator/pause", [&](std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
        std::lock_guard<std::mutex> lock(mtx);  // a step in progress finishes first
        stepper.pause();
        return true;
      });
  ros::ServiceServer resume_srv = nh.advertiseService<std_srvs::Empty::Request, std_srvs::Empty::Response>(
      "/simulator/resume", [&](std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
        std::lock_guard<std::mutex> lock(mtx);
        stepper.resume();
        cv.notify_all();
        return true;
      });
  ros::ServiceServer gt_srv = nh.advertiseService<explore_msgs::GetGroundTruth::Request, explore_msgs::GetGroundTruth::Response>(
      "/simulator/ground_truth", [&](explore_msgs::GetGroundTruth::Request&, explore_msgs::GetGroundTruth::Response& res) {
        res = gt_future.get().served;
        std::lock_guard<std::mutex> lock(mtx);
        res.reachable.header.stamp = ros::Time(sim.time());
        return true;
      });
  // The map frame starts at the robot's start pose (REP 105 here: map = odom = start at t = 0).
  ros::ServiceServer alignment_srv =
      nh.advertiseService<explore_msgs::MeasureMapAlignment::Request, explore_msgs::MeasureMapAlignment::Response>(
          "/simulator/map_alignment",
          [&](explore_msgs::MeasureMapAlignment::Request& req, explore_msgs::MeasureMapAlignment::Response& res) {
            sls::slam::OccupancyGridData map;
            res.success = ros_conversions::occupancyGridDataOf(req.map, &map, &res.message);
            if (!res.success) return true;
            const auto a = sls::slam_evaluation::measureMapAlignment(map, gt_future.get().walls, world.start);
            res.occupied_cells = a.occupied;
            res.outside_truth = a.outside;
            res.within_1_cell = a.occupied ? static_cast<double>(a.within1) / a.occupied : 0.0;
            res.within_2_cells = a.occupied ? static_cast<double>(a.within2) / a.occupied : 0.0;
            return true;
          });

  {
    geometry_msgs::PoseStamped sp;
    sp.header.frame_id = "world";
    sp.header.stamp = ros::Time(0.0);
    sp.pose = ros_conversions::poseMsg(world.start);
    start_pub.publish(sp);
    geometry_msgs::TransformStamped laser_tf;
    laser_tf.header.frame_id = "base_link";
    laser_tf.child_frame_id = "base_laser";
    laser_tf.transform = ros_conversions::transformMsg(cfg.laser.mount);
    static_tf.sendTransform(laser_tf);
  }

  ros::AsyncSpinner spinner(2);
  spinner.start();

  if (lockstep)
    ROS_INFO("simulator: lockstep with %zu consumer(s) in %zu stage(s), watchdog %.0f s (%.0f s to join)",
             setup.stepper.consumers.size(), stepper.stages().size(), setup.stepper.lockstep_timeout,
             setup.stepper.lockstep_start_timeout);
  // The loop (doc/lockstep.md; free-running: doc/simulator.md, Time): the stepper decides, this only
  // carries it out.
  while (ros::ok()) {
    double sleep = 0.0;
    {
      std::unique_lock<std::mutex> lock(mtx);
      sls::StepperActions a = stepper.next(steadySeconds());
      for (const auto& l : a.logs) {
        if (l.level == sls::StepperLog::kError) ROS_ERROR("simulator: %s", l.text.c_str());
        else ROS_INFO("simulator: %s", l.text.c_str());
      }
      if (a.fell_behind) ROS_WARN_THROTTLE(10.0, "simulator: cannot keep real_time_factor %.1f; running slower",
                                         setup.stepper.real_time_factor);
      if (a.step) outputs.step(*a.step);
      if (a.release) outputs.release(*a.release);
      if (a.wait > 0) cv.wait_for(lock, std::chrono::duration<double>(a.wait));
      sleep = a.sleep;
    }
    if (sleep > 0) ros::WallDuration(sleep).sleep();
  }
  if (lockstep)
    ROS_INFO("simulator: lockstep: %lld steps released, %u watchdog expiries", stepper.stepsReleased(),
             stepper.timeouts());
  spinner.stop();
  return 0;
}
