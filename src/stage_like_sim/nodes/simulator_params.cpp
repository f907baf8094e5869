// The simulator node's ~parameters (doc/simulator.md), read in the order the node always read them:
// refusals are logged where they are found, and nothing is started before all of them are in.
#include "simulator_params.h"

#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <vector>

#include <ros/console.h>

#include "stage_like_sim/world/laser_selection.h"
#include "stage_like_sim/world/pose_text.h"
#include "stage_like_sim/world/world_simulation_config.h"

namespace sls = stage_like_sim;

namespace simulator_params {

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

}  // namespace

int readSetup(const ros::NodeHandle& pnh, SimulatorSetup& out) {
  std::string& world_path = out.world_path;
  if (!pnh.getParam("world", world_path) || world_path.empty()) {
    ROS_FATAL("simulator: parameter ~world (a Stage .world or map_server .yaml) is required");
    std::cerr << "simulator: parameter ~world is required" << std::endl;
    return 2;
  }
  sls::StepperParams& sp = out.stepper;
  const double rtf = sp.real_time_factor = param(pnh, "real_time_factor", 10.0);
  const int seed = param(pnh, "seed", 0);
  sp.lockstep = param(pnh, "lockstep", false);
  sp.lockstep_timeout = param(pnh, "lockstep_timeout", 30.0);
  sp.lockstep_start_timeout = param(pnh, "lockstep_start_timeout", 120.0);
  if (sp.lockstep) {
    try {
      sp.consumers = readConsumers(pnh);
      if (sp.consumers.empty()) throw std::runtime_error("~lockstep_consumers is empty");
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
  sls::LoadedWorld& world = out.world;
  try {
    sls::Pose2D start;
    if (readStartPose(pnh, start)) lo.start_pose = start;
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
  sls::SimulationConfig& cfg = out.config = sls::worldSimulationConfig(world.description, chosen);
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
  out.ground_truth_resolution = param(pnh, "ground_truth_resolution", 0.1);
  sp.clock_max_wall_rate = param(pnh, "clock_max_wall_rate", 500.0);
  const std::string problem = oe.size() == 3 ? sls::simulationConfigProblem(cfg) : "~odom_error needs 3 values";
  if (!problem.empty()) {
    ROS_FATAL("simulator: invalid parameters: %s (see doc/simulator.md)", problem.c_str());
    return 1;
  }
  cfg.odom_noise.error_x = oe[0];
  cfg.odom_noise.error_y = oe[1];
  cfg.odom_noise.error_yaw = oe[2];
  return 0;
}

}  // namespace simulator_params
