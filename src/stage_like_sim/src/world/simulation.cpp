// The ROS-free simulation loop (see simulation.h).
#include "stage_like_sim/world/simulation.h"

#include <algorithm>
#include <stdexcept>

namespace stage_like_sim {

Simulation::Simulation(GridMap grid, Pose2D start, const SimulationConfig& config)
    : grid_(std::move(grid)), config_(config), start_(start), rng_(config.seed),
      checker_(grid_, config.robot_radius), laser_(config.laser),
      scan_schedule_(config.laser_rate > 0 ? config.laser_rate : 1.0),
      odom_schedule_(config.odom_rate > 0 ? config.odom_rate : 1.0) {
  if (!(config_.physics_dt > 0)) throw std::invalid_argument("physics_dt must be positive");
  if (!(config_.laser_rate > 0) || !(config_.odom_rate > 0)) throw std::invalid_argument("rates must be positive");
  const double substep = 0.5 * std::min(grid_.resolution(), config_.robot_radius);
  robot_ = std::make_unique<DiffDriveRobot>(checker_, start, config_.limits, substep);
  odom_ = std::make_unique<OdometryModel>(config_.odom_noise, rng_);
}

void Simulation::setCommand(double linear, double angular) {
  cmd_v_ = linear;
  cmd_w_ = angular;
  cmd_time_ = time();
}

Simulation::Events Simulation::step() {
  Events ev;
  const bool timed_out = config_.cmd_vel_timeout > 0 && time() - cmd_time_ > config_.cmd_vel_timeout;
  const Pose2D before = robot_->pose();
  stall_accum_ |= robot_->step(timed_out ? 0.0 : cmd_v_, timed_out ? 0.0 : cmd_w_, config_.physics_dt);
  odom_->update(before, robot_->pose());
  ++steps_;
  // Sensors fire at multiples of their period: 10 Hz gives scans at 0.1, 0.2, ... s.
  const double t = time();
  if (scan_schedule_.due(t)) {
    // The collision checker's clearance field doubles as the laser's skip distance (same ranges).
    laser_.scan(grid_, robot_->pose(), rng_, ranges_, checker_.clearance().data());
    scan_time_ = t;
    ev.scan = true;
  }
  if (odom_schedule_.due(t)) {
    ev.odom = true;
    stall_reported_ = stall_accum_;
    stall_accum_ = false;
  }
  return ev;
}

const ReachableArea& Simulation::reachable() {
  if (!reachable_)
    reachable_ = std::make_unique<ReachableArea>(computeReachableArea(grid_, start_.x, start_.y, config_.robot_radius, &checker_.clearance()));
  return *reachable_;
}

}  // namespace stage_like_sim
