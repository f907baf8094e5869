// ROS adapter for the stage_like_sim simulation (the Stage stand-in, thesis §5.1.2):
// parameters -> SimulationConfig, the simulation loop paced by wall time with
// /clock published by this node, messages out, /cmd_vel and services in.
// With ~lockstep (what sync:=true means, doc/interfaces.md) the clock moves to the next step only when every
// consumer has answered for the previous one (README "Lockstep"; the handshake is the ROS-free
// LockstepBarrier, this file only translates messages).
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

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <future>
#include <cmath>
#include <iostream>
#include <mutex>
#include <optional>
#include <set>

#include "ros_conversions.h"
#include "stage_like_sim/lockstep/lockstep_barrier.h"
#include "stage_like_sim/world/ground_truth_raster.h"
#include "stage_like_sim/world/laser_selection.h"
#include "stage_like_sim/world/pose_text.h"
#include "stage_like_sim/world/real_time_pacer.h"
#include "stage_like_sim/world/simulation.h"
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

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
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

  // Latched in lockstep: a node that subscribes while the clock stands at a step still learns the time.
  ros::Publisher clock_pub = nh.advertise<rosgraph_msgs::Clock>("/clock", 10, lockstep);
  ros::Publisher scan_pub = nh.advertise<sensor_msgs::LaserScan>("/scan", 10);
  ros::Publisher odom_pub = nh.advertise<nav_msgs::Odometry>("/odom", 20);
  ros::Publisher gt_pub = nh.advertise<nav_msgs::Odometry>("/base_pose_ground_truth", 20);
  ros::Publisher stall_pub = nh.advertise<std_msgs::Bool>("/stall", 20);
  ros::Publisher start_pub = nh.advertise<geometry_msgs::PoseStamped>("/simulator/start_pose", 1, true);
  tf2_ros::TransformBroadcaster tf_pub;
  tf2_ros::StaticTransformBroadcaster static_tf;

  std::mutex mtx;
  std::atomic<bool> paused{false}, reanchor{false};

  // Lockstep state: the barrier and the simulator's own count of /cmd_vel messages, under lock_mtx
  // (the spinner threads fill them in, the loop below waits on lock_cv).
  std::mutex lock_mtx;
  std::condition_variable lock_cv;
  sls::lockstep::LockstepBarrier barrier(consumers);
  std::uint64_t cmd_received = 0;
  barrier.received("cmd_vel", 0);

  ros::Subscriber cmd_sub = nh.subscribe<geometry_msgs::Twist>("/cmd_vel", 10, [&](const geometry_msgs::TwistConstPtr& m) {
    if (lockstep) {  // counted before it is used, so the barrier never lets a step start without it
      std::lock_guard<std::mutex> lock(mtx);
      if (std::isfinite(m->linear.x) && std::isfinite(m->angular.z)) sim.setCommand(m->linear.x, m->angular.z);
      std::lock_guard<std::mutex> l(lock_mtx);
      barrier.received("cmd_vel", ++cmd_received);
      lock_cv.notify_all();
    }
    if (!std::isfinite(m->linear.x) || !std::isfinite(m->angular.z)) {
      ROS_WARN_THROTTLE(5.0, "simulator: ignoring a non-finite /cmd_vel");
      return;
    }
    if (lockstep) return;
    std::lock_guard<std::mutex> lock(mtx);
    sim.setCommand(m->linear.x, m->angular.z);
  });
  ros::Subscriber done_sub;
  ros::Publisher step_pub;
  // Consumers that said when joining (key kOwnStepTopic) that they listen on /simulator/step/<name>
  // get their stage's messages there only; /simulator/step carries the stages of the others. Each
  // consumer then receives just its own stage's message instead of every stage's.
  std::map<std::string, ros::Publisher> own_step_pubs;
  std::set<std::string> own_topic;  // under lock_mtx
  if (lockstep) {
    // Latched, so a consumer that subscribes late still gets the step it is waited for.
    step_pub = nh.advertise<explore_msgs::LockstepStep>("/simulator/step", 10, true);
    for (const auto& c : consumers)
      own_step_pubs[c.first] = nh.advertise<explore_msgs::LockstepStep>("/simulator/step/" + c.first, 10, true);
    done_sub = nh.subscribe<explore_msgs::LockstepDone>(
        "/simulator/step_done", 100, [&](const explore_msgs::LockstepDone::ConstPtr& m) {
          sls::lockstep::Counters c;
          for (std::size_t i = 0; i < m->keys.size() && i < m->values.size(); ++i) c[m->keys[i]] = m->values[i];
          std::lock_guard<std::mutex> l(lock_mtx);
          if (c.count(sls::lockstep::LockstepBarrier::kOwnStepTopic) && own_step_pubs.count(m->consumer))
            own_topic.insert(m->consumer);
          const bool was_lost = barrier.lost(m->consumer);
          if (!barrier.done(m->consumer, static_cast<sls::lockstep::Stamp>(m->stamp.toNSec()), c))
            ROS_WARN_THROTTLE(30.0, "simulator: lockstep answer from '%s', which is not in ~lockstep_consumers",
                              m->consumer.c_str());
          else if (was_lost && !barrier.lost(m->consumer))
            ROS_WARN("simulator: lockstep consumer '%s' answers again; waiting for it from now on", m->consumer.c_str());
          lock_cv.notify_all();
        });
  }
  ros::ServiceServer pause_srv = nh.advertiseService<std_srvs::Empty::Request, std_srvs::Empty::Response>(
      "/simulator/pause", [&](std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
        std::lock_guard<std::mutex> lock(mtx);  // a step in progress finishes first
        paused = true;
        return true;
      });
  ros::ServiceServer resume_srv = nh.advertiseService<std_srvs::Empty::Request, std_srvs::Empty::Response>(
      "/simulator/resume", [&](std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
        if (paused.exchange(false)) reanchor = true;
        lock_cv.notify_all();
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

  sensor_msgs::LaserScan scan;
  scan.header.frame_id = "base_laser";
  scan.angle_min = static_cast<float>(cfg.laser.angleMin());
  scan.angle_max = static_cast<float>(-cfg.laser.angleMin());
  scan.angle_increment = static_cast<float>(cfg.laser.angleIncrement());
  scan.time_increment = 0.0f;
  scan.scan_time = static_cast<float>(1.0 / cfg.laser_rate);
  scan.range_min = static_cast<float>(cfg.laser.range_min);
  scan.range_max = static_cast<float>(cfg.laser.range_max);

  ros::WallTime last_clock(0, 0);
  sls::RealTimePacer pacer(rtf, 0.5);  // 0.5 wall s of backlog before the simulator gives up catching up
  pacer.anchor(steadySeconds(), sim.time());
  auto publishClock = [&](double t) {
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(t);
    clock_pub.publish(c);
    last_clock = ros::WallTime::now();
  };
  // What one physics step produced, for its publications.
  struct StepOutput {
    sls::Simulation::Events ev;
    double t = 0.0, v = 0.0, w = 0.0;
    sls::Pose2D truth, odom;
    bool stall = false;
    bool release = false;  // lockstep: the consumers are released for this step
  };
  // The step's sensor messages (not /clock), all stamped with its time; caller holds mtx.
  auto publishData = [&](const StepOutput& s) {
    const ros::Time stamp(s.t);
    if (s.ev.odom) {
      nav_msgs::Odometry o;
      o.header.stamp = stamp;
      o.header.frame_id = "odom";
      o.child_frame_id = "base_link";
      o.pose.pose = ros_conversions::poseMsg(s.odom);
      o.twist.twist.linear.x = s.v;  // the wheel velocities, as Stage reports them
      o.twist.twist.angular.z = s.w;
      odom_pub.publish(o);
      geometry_msgs::TransformStamped tf;
      tf.header = o.header;
      tf.child_frame_id = "base_link";
      tf.transform = ros_conversions::transformMsg(s.odom);
      tf_pub.sendTransform(tf);
      nav_msgs::Odometry g;
      g.header.stamp = stamp;
      g.header.frame_id = "world";
      g.child_frame_id = "base_link";
      g.pose.pose = ros_conversions::poseMsg(s.truth);
      g.twist.twist.linear.x = s.v;
      g.twist.twist.angular.z = s.w;
      gt_pub.publish(g);
      std_msgs::Bool b;
      b.data = s.stall;
      stall_pub.publish(b);
    }
    if (s.ev.scan) {
      scan.header.stamp = stamp;
      scan_pub.publish(scan);
    }
  };
  // One physics step with its publications. False when the step has to wait (real-time factor, pause).
  // The lock covers the step and its publications, so once /simulator/pause has returned no message
  // of a later step can appear. In lockstep the clock is published only with the steps the consumers
  // are released for, so no node ever sees a time in between; with hold_data the step's sensor
  // messages wait for publishData (the first step: published once every consumer has joined).
  auto stepOnce = [&](StepOutput* out, bool hold_data) {
    if (reanchor.exchange(false)) pacer.anchor(steadySeconds(), sim.time());
    const sls::RealTimePacer::Decision pace = pacer.check(steadySeconds(), sim.time(), cfg.physics_dt);
    if (pace.wait > 0) {
      ros::WallDuration(std::min(pace.wait, 0.01)).sleep();
      return false;
    }
    // In lockstep waiting for the consumers is the point; only the free-running mode warns.
    if (pace.fell_behind && !lockstep)
      ROS_WARN_THROTTLE(10.0, "simulator: cannot keep real_time_factor %.1f; running slower", rtf);
    StepOutput o;
    std::lock_guard<std::mutex> lock(mtx);
    if (paused) return false;
    o.ev = sim.step();
    o.t = sim.time();
    o.truth = sim.truePose();
    o.odom = sim.odomPose();
    o.v = sim.linearVelocity();
    o.w = sim.angularVelocity();
    o.stall = sim.stalledSinceLastOdom();
    if (o.ev.scan) scan.ranges = sim.ranges();
    // In lockstep the clock moves only to the steps the consumers are released for (the first one,
    // then scans and the steps someone announced): no node handles a step in between, and each
    // /clock message reaches every node of the stack, so the passed steps' clock was pure cost.
    if (lockstep && (o.ev.scan || o.ev.odom)) {
      std::lock_guard<std::mutex> l(lock_mtx);
      o.release = hold_data || barrier.needsRelease(static_cast<sls::lockstep::Stamp>(ros::Time(o.t).toNSec()), o.ev.scan);
    }
    if (lockstep ? o.release
                 : (o.ev.scan || o.ev.odom || (ros::WallTime::now() - last_clock).toSec() >= 1.0 / clock_rate))
      publishClock(o.t);
    if (!hold_data) publishData(o);
    *out = o;
    return true;
  };

  if (!lockstep) {
    while (ros::ok()) {
      if (paused) {
        ros::WallDuration(0.001).sleep();
        continue;
      }
      StepOutput o;
      stepOnce(&o, false);
    }
    spinner.stop();
    return 0;
  }

  // Lockstep (README "Lockstep"): run physics to the next step that publishes something (odometry
  // or a scan) and some consumer needs (a scan, or the next step one of them announced), release the
  // consumers stage by stage, wait for all their answers and for every /cmd_vel they announced, then
  // go on. Joining waits ~lockstep_start_timeout for the consumers to come up; a stage
  // ~lockstep_timeout, after which the missing consumers are marked lost (logged loudly, counted in
  // every step message) and the simulation goes on.
  const std::vector<int>& stages = barrier.stages();
  ROS_INFO("simulator: lockstep with %zu consumer(s) in %zu stage(s), watchdog %.0f s (%.0f s to join)",
           consumers.size(), stages.size(), lockstep_timeout, lockstep_start_timeout);
  sls::lockstep::StepWatchdog watchdog(lockstep_start_timeout);
  std::uint32_t timeouts = 0;
  ros::Time step_stamp;
  sls::Simulation::Events step_ev;
  std::size_t stage_index = 0;
  bool waiting = false;
  long long steps = 0;
  auto release = [&](std::size_t index) {  // lock_mtx held
    explore_msgs::LockstepStep m;
    m.stamp = step_stamp;
    m.stage = static_cast<std::uint8_t>(stages[index]);
    m.consumers = barrier.consumersOf(stages[index]);
    m.scan = step_ev.scan;
    m.odom = step_ev.odom;
    m.timeouts = timeouts;
    for (const auto& a : barrier.answers()) {
      explore_msgs::LockstepDone d;
      d.consumer = a.name;
      d.stamp.fromNSec(a.stamp < 0 ? 0 : static_cast<std::uint64_t>(a.stamp));
      for (const auto& kv : a.counters) {
        d.keys.push_back(kv.first);
        d.values.push_back(kv.second);
      }
      m.done.push_back(d);
    }
    bool shared = false;
    for (const auto& c : m.consumers) {
      if (own_topic.count(c)) own_step_pubs[c].publish(m);
      else shared = true;
    }
    if (shared) step_pub.publish(m);
    stage_index = index;
    watchdog.setTimeout(lockstep_timeout);
    watchdog.arm(steadySeconds());
  };
  // Every consumer joins (answers for stamp 0 once its inputs are connected) before the first step's
  // messages go out, so no node misses them and every run starts from the same state. The clock
  // already stands at the first step (latched): nodes that wait for a valid time before they can
  // come up (actionlib's client does) need it.
  StepOutput first;
  while (ros::ok()) {
    if (stepOnce(&first, true) && (first.ev.scan || first.ev.odom)) break;
    if (paused) ros::WallDuration(0.001).sleep();
  }
  watchdog.arm(steadySeconds());
  while (ros::ok()) {
    std::unique_lock<std::mutex> l(lock_mtx);
    std::vector<std::string> owed;
    for (int s : stages)
      for (const auto& n : barrier.missing(s, 0)) owed.push_back(n);
    if (owed.empty()) break;
    if (watchdog.expired(steadySeconds())) {
      ++timeouts;
      ROS_ERROR("simulator: LOCKSTEP WATCHDOG: %s did not join within %.0f s; starting without them (this run is no "
                "longer reproducible)", joined(owed).c_str(), watchdog.timeout());
      barrier.markLost(owed, 0);
      break;
    }
    lock_cv.wait_for(l, std::chrono::milliseconds(5));
  }
  ROS_INFO("simulator: lockstep: every consumer has joined; starting the clock");
  {
    std::lock_guard<std::mutex> lock(mtx);
    publishData(first);
    std::lock_guard<std::mutex> l(lock_mtx);
    step_stamp = ros::Time(first.t);
    step_ev = first.ev;
    waiting = true;
    ++steps;
    release(0);
  }
  while (ros::ok()) {
    if (waiting) {
      std::unique_lock<std::mutex> l(lock_mtx);
      const double now = steadySeconds();
      if (paused) {  // the navigator's pause (doc/thesis_choices.md item 7): no step, and no watchdog either
        watchdog.suspend(now);
        lock_cv.wait_for(l, std::chrono::milliseconds(2));
        continue;
      }
      watchdog.resume(now);
      const sls::lockstep::Stamp k = static_cast<sls::lockstep::Stamp>(step_stamp.toNSec());
      const std::vector<std::string> owed = barrier.missing(stages[stage_index], k);
      const auto in_flight = barrier.inFlight();
      if (!owed.empty() || (stage_index + 1 == stages.size() && !in_flight.empty())) {
        if (!watchdog.expired(now)) {
          lock_cv.wait_for(l, std::chrono::milliseconds(2));
          continue;
        }
        ++timeouts;
        if (!owed.empty()) {
          ROS_ERROR("simulator: LOCKSTEP WATCHDOG: no answer from %s for the step at %.3f s after %.0f s; going on "
                    "without them (this run is no longer reproducible)", joined(owed).c_str(), step_stamp.toSec(),
                    watchdog.timeout());
          barrier.markLost(owed, k);
        } else {
          ROS_ERROR("simulator: LOCKSTEP WATCHDOG: %llu announced /cmd_vel message(s) did not arrive within %.0f s; "
                    "going on without them (this run is no longer reproducible)",
                    static_cast<unsigned long long>(in_flight.begin()->second), watchdog.timeout());
          barrier.received("cmd_vel", cmd_received + in_flight.begin()->second);
          cmd_received += in_flight.begin()->second;
        }
        watchdog.arm(now);
        continue;
      }
      if (stage_index + 1 < stages.size()) {
        release(stage_index + 1);
        continue;
      }
      waiting = false;  // every stage answered: the clock may move
    }
    StepOutput o;
    if (paused || !stepOnce(&o, false) || !(o.ev.scan || o.ev.odom)) {
      if (paused) ros::WallDuration(0.001).sleep();
      continue;
    }
    std::lock_guard<std::mutex> l(lock_mtx);
    // A step no consumer needs (no scan, before everyone's announced next step) is published and
    // passed: they read its messages with the next release.
    if (!o.release) continue;
    step_stamp = ros::Time(o.t);
    step_ev = o.ev;
    waiting = true;
    ++steps;
    release(0);
  }
  ROS_INFO("simulator: lockstep: %lld steps released, %u watchdog expiries", steps, timeouts);
  spinner.stop();
  return 0;
}
