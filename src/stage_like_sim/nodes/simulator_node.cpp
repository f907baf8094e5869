// ROS adapter for the stage_like_sim simulation (the Stage stand-in, thesis §5.1.2):
// parameters -> SimulationConfig, /cmd_vel, the lockstep answers and the services in, /clock and the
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

#include <chrono>
#include <condition_variable>
#include <future>
#include <cmath>
#include <iostream>
#include <mutex>
#include <optional>

#include "ros_conversions.h"
#include "stage_like_sim/world/ground_truth_raster.h"
#include "stage_like_sim/world/laser_selection.h"
#include "stage_like_sim/world/pose_text.h"
#include "stage_like_sim/world/simulation.h"
#include "stage_like_sim/world/simulation_stepper.h"
#include "stage_like_sim/world/world_loader.h"
#include "stage_like_sim/world/world_simulation_config.h"

namespace sls = stage_like_sim;

namespace {

// ~start_pose: [x, y, yaw] or "x,y,yaw" (yaw in radians); empty or absent = the world's.
bool readStartPose(const ros::NodeHandle& pnh, sls::Pose2D& out) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam("start_pose", v)) return false;
  try {
    if (v.getType() == XmlRpc::XmlRpcValue::TypeArray) {
      std::vector<double> vals;
      for (int i = 0; i < v.size(); ++i) {
        if (v[i].getType() == XmlRpc::XmlRpcValue::TypeInt) vals.push_back(static_cast<int>(v[i]));
        else if (v[i].getType() == XmlRpc::XmlRpcValue::TypeDouble) vals.push_back(static_cast<double>(v[i]));
        else throw std::runtime_error("~start_pose must contain numbers");
      }
      out = sls::poseFromValues(vals);
      return true;
    }
    if (v.getType() != XmlRpc::XmlRpcValue::TypeString)
      throw std::runtime_error("~start_pose must be [x, y, yaw] or \"x,y,yaw\"");
    const std::optional<sls::Pose2D> p = sls::parsePoseText(static_cast<std::string>(v));
    if (p) out = *p;
    return p.has_value();
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("~start_pose ") + e.what());
  }
}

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

template <typename T>
T param(const ros::NodeHandle& pnh, const std::string& name, T fallback) {
  T v;
  return pnh.getParam(name, v) ? v : fallback;
}

// ~lockstep_consumers: {name: stage, ...}; absent = the navigation.launch stack (grid_slam, then the planner).
std::map<std::string, int> readConsumers(const ros::NodeHandle& pnh) {
  XmlRpc::XmlRpcValue v;
  if (!pnh.getParam("lockstep_consumers", v)) return {{"grid_slam", 0}, {"move_base", 1}};
  if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    throw std::runtime_error("~lockstep_consumers must be a dictionary {node name: stage}");
  std::map<std::string, int> out;
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (it->second.getType() != XmlRpc::XmlRpcValue::TypeInt)
      throw std::runtime_error("~lockstep_consumers: the stage of '" + it->first + "' must be an integer");
    out[it->first] = static_cast<int>(it->second);
  }
  return out;
}

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The /scan message without its stamp and ranges, which change with each scan.
sensor_msgs::LaserScan scanTemplate(const sls::SimulationConfig& cfg) {
  sensor_msgs::LaserScan scan;
  scan.header.frame_id = "base_laser";
  scan.angle_min = static_cast<float>(cfg.laser.angleMin());
  scan.angle_max = static_cast<float>(-cfg.laser.angleMin());
  scan.angle_increment = static_cast<float>(cfg.laser.angleIncrement());
  scan.time_increment = 0.0f;
  scan.scan_time = static_cast<float>(1.0 / cfg.laser_rate);
  scan.range_min = static_cast<float>(cfg.laser.range_min);
  scan.range_max = static_cast<float>(cfg.laser.range_max);
  return scan;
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

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "simulator");
  ros::NodeHandle nh, pnh("~");

  std::string world_path;
  if (!pnh.getParam("world", world_path) || world_path.empty()) {
    ROS_FATAL("simulator: parameter ~world (a Stage .world or map_server .yaml) is required");
    std::cerr << "simulator: parameter ~world is required" << std::endl;
    return 2;
  }
  const double rtf = param(pnh, "real_time_factor", 10.0);
  const int seed = param(pnh, "seed", 0);
  const bool lockstep = param(pnh, "lockstep", false);
  const double lockstep_timeout = param(pnh, "lockstep_timeout", 30.0);
  const double lockstep_start_timeout = param(pnh, "lockstep_start_timeout", 120.0);
  std::map<std::string, int> consumers;
  if (lockstep) {
    try {
      consumers = readConsumers(pnh);
      if (consumers.empty()) throw std::runtime_error("~lockstep_consumers is empty");
    } catch (const std::exception& e) {
      ROS_FATAL("simulator: %s", e.what());
      std::cerr << "simulator: " << e.what() << std::endl;
      return 1;
    }
  }

  sls::WorldLoadOptions lo;
  lo.robot_name = param<std::string>(pnh, "robot_name", "");
  lo.resolution = param(pnh, "resolution", 0.0);
  lo.robot_radius = param(pnh, "robot_radius", 0.2);
  sls::LoadedWorld world;
  try {
    sls::Pose2D sp;
    if (readStartPose(pnh, sp)) lo.start_pose = sp;
    if (!(lo.robot_radius > 0)) throw std::runtime_error("~robot_radius must be positive");
    if (rtf < 0) throw std::runtime_error("~real_time_factor must be >= 0");
    world = sls::loadWorld(world_path, lo);
  } catch (const std::exception& e) {
    ROS_FATAL("simulator: refusing world: %s", e.what());
    std::cerr << "simulator: refusing world: " << e.what() << std::endl;
    return 1;
  }
  for (const auto& w : world.description.warnings) ROS_WARN("simulator: %s", w.c_str());

  // Laser: the named ranger, else the one with the most samples; the world's settings, then params override.
  const auto& rangers = world.description.robot.rangers;
  const std::string laser_name = param<std::string>(pnh, "laser_name", "");
  const sls::RangerSpec* chosen = sls::selectLaser(rangers, laser_name);
  if (!laser_name.empty() && !chosen) {
    ROS_FATAL("simulator: ~laser_name '%s' matches no ranger of robot '%s'", laser_name.c_str(),
              world.description.robot.name.c_str());
    return 1;
  }
  sls::SimulationConfig cfg = sls::worldSimulationConfig(world.description, chosen);
  cfg.seed = static_cast<uint64_t>(seed);
  cfg.robot_radius = lo.robot_radius;
  if (chosen) {
    ROS_INFO("simulator: /scan from ranger '%s' (%s): %d samples, fov %.1f deg, range [%.2f, %.2f] m",
             chosen->name.c_str(), chosen->where.str().c_str(), chosen->samples, chosen->fov * 180 / M_PI,
             chosen->range_min, chosen->range_max);
  } else {
    ROS_INFO("simulator: the robot has no ranger in the world; using the default laser");
  }
  cfg.laser.range_min = param(pnh, "laser_range_min", cfg.laser.range_min);
  cfg.laser.range_max = param(pnh, "laser_range_max", cfg.laser.range_max);
  cfg.laser.fov = param(pnh, "laser_fov_deg", cfg.laser.fov * 180.0 / M_PI) * M_PI / 180.0;
  cfg.laser.samples = param(pnh, "laser_samples", cfg.laser.samples);
  cfg.laser.noise_sigma = param(pnh, "laser_noise_sigma", cfg.laser.noise_sigma);
  cfg.laser_rate = param(pnh, "laser_rate", cfg.laser_rate);
  cfg.odom_rate = param(pnh, "odom_rate", 20.0);
  cfg.physics_dt = 1.0 / param(pnh, "physics_rate", 100.0);
  cfg.cmd_vel_timeout = param(pnh, "cmd_vel_timeout", 1.0);
  cfg.limits.max_linear_speed = param(pnh, "max_linear_speed", cfg.limits.max_linear_speed);
  cfg.limits.max_angular_speed = param(pnh, "max_angular_speed", cfg.limits.max_angular_speed);
  cfg.limits.max_linear_accel = param(pnh, "max_linear_accel", cfg.limits.max_linear_accel);
  cfg.limits.max_angular_accel = param(pnh, "max_angular_accel", cfg.limits.max_angular_accel);
  const std::vector<double> oe = param(
      pnh, "odom_error", std::vector<double>{cfg.odom_noise.error_x, cfg.odom_noise.error_y, cfg.odom_noise.error_yaw});
  cfg.odom_noise.sigma_trans = param(pnh, "odom_sigma_trans", cfg.odom_noise.sigma_trans);
  cfg.odom_noise.sigma_rot = param(pnh, "odom_sigma_rot", cfg.odom_noise.sigma_rot);
  const double gt_res = param(pnh, "ground_truth_resolution", 0.1);
  const double clock_rate = param(pnh, "clock_max_wall_rate", 500.0);
  const std::string problem = oe.size() == 3 ? sls::simulationConfigProblem(cfg) : "~odom_error needs 3 values";
  if (!problem.empty()) {
    ROS_FATAL("simulator: invalid parameters: %s (see doc/simulator.md)", problem.c_str());
    return 1;
  }
  cfg.odom_noise.error_x = oe[0];
  cfg.odom_noise.error_y = oe[1];
  cfg.odom_noise.error_yaw = oe[2];

  sls::Simulation sim(world.grid, world.start, cfg);
  ROS_INFO("simulator: world %s: grid %d x %d at %.3f m, start (%.2f, %.2f, %.1f deg)", world_path.c_str(),
           sim.grid().width(), sim.grid().height(), sim.grid().resolution(), world.start.x, world.start.y,
           world.start.yaw * 180 / M_PI);
  // The ground truth (a flood fill and a distance transform over the whole grid) is
  // computed in the background so the simulation starts at once; the service waits
  // for it. Only this task calls sim.reachable(), which reads the immutable grid.
  std::shared_future<explore_msgs::GetGroundTruth::Response> gt_future =
      std::async(std::launch::async, [&sim, &world, gt_res]() {
        const auto& reach = sim.reachable();
        explore_msgs::GetGroundTruth::Response r;
        r.reachable = groundTruthMsg(sls::groundTruthRaster(sim.grid(), reach, gt_res));
        r.start_pose = ros_conversions::poseMsg(world.start);
        r.reachable_area_m2 = reach.area_m2;
        ROS_INFO("simulator: reachable free area %.2f m^2", reach.area_m2);
        return r;
      }).share();

  sls::StepperParams stepper_params;
  stepper_params.real_time_factor = rtf;
  stepper_params.clock_max_wall_rate = clock_rate;
  stepper_params.lockstep = lockstep;
  stepper_params.consumers = consumers;
  stepper_params.lockstep_timeout = lockstep_timeout;
  stepper_params.lockstep_start_timeout = lockstep_start_timeout;
  sls::SimulationStepper stepper(sim, stepper_params);
  // Everything the spinner threads and the loop below share is the stepper (and sim through it): one
  // mutex, held by the loop while it steps and publishes; the loop waits on cv for the next event.
  std::mutex mtx;
  std::condition_variable cv;

  // Latched in lockstep: a node that subscribes while the clock stands at a step still learns the time.
  ros::Publisher clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10, lockstep);
  ros::Publisher scan_pub = nh.advertise<sensor_msgs::LaserScan>("/scan", 10);
  ros::Publisher odom_pub = nh.advertise<nav_msgs::Odometry>("/odom", 20);
  ros::Publisher gt_pub = nh.advertise<nav_msgs::Odometry>("/base_pose_ground_truth", 20);
  ros::Publisher stall_pub = nh.advertise<std_msgs::Bool>("/stall", 20);
  ros::Publisher start_pub = nh.advertise<geometry_msgs::PoseStamped>("/simulator/start_pose", 1, true);
  tf2_ros::TransformBroadcaster tf_pub;
  tf2_ros::StaticTransformBroadcaster static_tf;

  ros::Subscriber cmd_sub = nh.subscribe<geometry_msgs::Twist>("/cmd_vel", 10, [&](const geometry_msgs::TwistConstPtr& m) {
    std::lock_guard<std::mutex> lock(mtx);
    if (!stepper.onCommand(m->linear.x, m->angular.z))
      ROS_WARN_THROTTLE(5.0, "simulator: ignoring a non-finite /cmd_vel");
    cv.notify_all();
  });
  ros::Subscriber done_sub;
  ros::Publisher step_pub;
  // Consumers that joined with own_step_topic get their stage's messages on /simulator/step/<name> only
  // (doc/lockstep.md); /simulator/step carries the stages of the others.
  std::map<std::string, ros::Publisher> own_step_pubs;
  if (lockstep) {
    // Latched, so a consumer that subscribes late still gets the step it is waited for.
    step_pub = nh.advertise<explore_msgs::LockstepStep>("/simulator/step", 10, true);
    for (const auto& c : consumers)
      own_step_pubs[c.first] = nh.advertise<explore_msgs::LockstepStep>("/simulator/step/" + c.first, 10, true);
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
        res = gt_future.get();
        std::lock_guard<std::mutex> lock(mtx);
        res.reachable.header.stamp = ros::Time(sim.time());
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

  sensor_msgs::LaserScan scan = scanTemplate(cfg);
  // A step's publications: /clock, then its sensor messages, all stamped with its time.
  auto publishStep = [&](sls::StepOutputs& s) {
    const ros::Time stamp(s.t);
    if (s.clock) {
      rosgraph_msgs::Clock c;
      c.clock = stamp;
      clock_pub.publish(c);
    }
    if (!s.data) return;
    if (s.ev.odom) {
      const nav_msgs::Odometry o = odometryMsg(stamp, "odom", s.odom, s.v, s.w);
      odom_pub.publish(o);
      geometry_msgs::TransformStamped tf;
      tf.header = o.header;
      tf.child_frame_id = "base_link";
      tf.transform = ros_conversions::transformMsg(s.odom);
      tf_pub.sendTransform(tf);
      gt_pub.publish(odometryMsg(stamp, "world", s.truth, s.v, s.w));
      std_msgs::Bool b;
      b.data = s.stall;
      stall_pub.publish(b);
    }
    if (s.ev.scan) {
      scan.header.stamp = stamp;
      scan.ranges = std::move(s.ranges);
      scan_pub.publish(scan);
    }
  };
  auto publishRelease = [&](const sls::StepRelease& r) {
    const explore_msgs::LockstepStep m = stepMsg(r);
    for (const auto& c : r.own_topic) own_step_pubs[c].publish(m);
    if (r.shared) step_pub.publish(m);
  };

  if (lockstep)
    ROS_INFO("simulator: lockstep with %zu consumer(s) in %zu stage(s), watchdog %.0f s (%.0f s to join)",
             consumers.size(), stepper.stages().size(), lockstep_timeout, lockstep_start_timeout);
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
      if (a.fell_behind) ROS_WARN_THROTTLE(10.0, "simulator: cannot keep real_time_factor %.1f; running slower", rtf);
      if (a.step) publishStep(*a.step);
      if (a.release) publishRelease(*a.release);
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
