#include "stage_like_sim/world/world_simulation_config.h"

#include <cmath>

namespace stage_like_sim {

SimulationConfig worldSimulationConfig(const WorldDescription& world, const RangerSpec* laser) {
  SimulationConfig cfg;
  if (laser) {
    cfg.laser.range_min = laser->range_min;
    cfg.laser.range_max = laser->range_max;
    cfg.laser.fov = laser->fov;
    cfg.laser.samples = laser->samples;
    cfg.laser.mount = laser->pose;
    if (laser->noise_sigma >= 0) cfg.laser.noise_sigma = laser->noise_sigma;
  }
  cfg.laser_rate = 1.0 / world.interval_sim;  // Stage updates its sensors once per interval_sim
  const RobotSpec& rs = world.robot;
  if (rs.max_linear_speed > 0) cfg.limits.max_linear_speed = rs.max_linear_speed;
  if (rs.max_angular_speed > 0) cfg.limits.max_angular_speed = rs.max_angular_speed;
  if (rs.max_linear_accel > 0) cfg.limits.max_linear_accel = rs.max_linear_accel;
  if (rs.max_angular_accel > 0) cfg.limits.max_angular_accel = rs.max_angular_accel;
  if (rs.odom_error.size() == 3) {
    cfg.odom_noise.error_x = rs.odom_error[0];
    cfg.odom_noise.error_y = rs.odom_error[1];
    cfg.odom_noise.error_yaw = rs.odom_error[2];
  }
  return cfg;
}

std::string simulationConfigProblem(const SimulationConfig& c) {
  const LaserConfig& l = c.laser;
  if (l.samples < 1) return "the laser needs at least one sample";
  if (!(l.range_min >= 0 && l.range_max > l.range_min)) return "the laser range needs 0 <= range_min < range_max";
  if (!(l.fov > 0 && l.fov <= 2 * M_PI + 1e-9)) return "the laser field of view must be in (0, 360] degrees";
  if (!(c.laser_rate > 0 && c.odom_rate > 0 && c.physics_dt > 0)) return "the laser, odometry and physics rates must be positive";
  if (!(c.limits.max_linear_speed > 0 && c.limits.max_angular_speed > 0)) return "the speed limits must be positive";
  return "";
}

}  // namespace stage_like_sim
