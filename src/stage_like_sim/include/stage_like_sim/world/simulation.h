// The simulation loop without ROS: fixed physics step, robot motion from the
// last velocity command, odometry, laser scans at their own rates. Everything
// random comes from one generator seeded with `seed`, so a run is
// reproducible given the seed and the timing of the commands.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "stage_like_sim/world/diff_drive_robot.h"
#include "stage_like_sim/world/disc_collision.h"
#include "stage_like_sim/world/grid_map.h"
#include "stage_like_sim/world/laser_model.h"
#include "stage_like_sim/world/odometry_model.h"
#include "stage_like_sim/world/sensor_schedule.h"
#include "stage_like_sim/world/reachable_area.h"

namespace stage_like_sim {

struct SimulationConfig {
  double robot_radius = 0.2;
  double physics_dt = 0.01;      // s of simulated time per step
  double laser_rate = 10.0;      // Hz (simulated time)
  double odom_rate = 20.0;       // Hz
  double cmd_vel_timeout = 1.0;  // s without /cmd_vel before the robot stops; <= 0 disables
  DriveLimits limits;
  OdometryNoise odom_noise;
  LaserConfig laser;
  uint64_t seed = 0;
};

class Simulation {
 public:
  Simulation(GridMap grid, Pose2D start, const SimulationConfig& config);

  struct Events {
    bool scan = false;  // a new scan is ready (ranges())
    bool odom = false;  // time to publish odometry / ground truth / stall
  };
  void setCommand(double linear, double angular);
  Events step();

  double time() const { return static_cast<double>(steps_) * config_.physics_dt; }
  const Pose2D& truePose() const { return robot_->pose(); }
  const Pose2D& start() const { return start_; }
  const Pose2D& odomPose() const { return odom_->pose(); }
  double linearVelocity() const { return robot_->linearVelocity(); }
  double angularVelocity() const { return robot_->angularVelocity(); }
  // True if the robot touched an obstacle since the previous odometry event.
  bool stalledSinceLastOdom() const { return stall_reported_; }
  const std::vector<float>& ranges() const { return ranges_; }
  double scanTime() const { return scan_time_; }
  const GridMap& grid() const { return grid_; }
  const LaserModel& laser() const { return laser_; }
  const SimulationConfig& config() const { return config_; }
  const ReachableArea& reachable();  // computed on first use

 private:
  GridMap grid_;
  SimulationConfig config_;
  Pose2D start_;
  std::mt19937_64 rng_;
  DiscCollisionChecker checker_;
  std::unique_ptr<DiffDriveRobot> robot_;
  std::unique_ptr<OdometryModel> odom_;
  LaserModel laser_;
  std::vector<float> ranges_;
  double scan_time_ = 0.0;
  uint64_t steps_ = 0;
  double cmd_v_ = 0.0, cmd_w_ = 0.0, cmd_time_ = 0.0;
  SensorSchedule scan_schedule_, odom_schedule_;
  bool stall_accum_ = false, stall_reported_ = false;
  std::unique_ptr<ReachableArea> reachable_;
};

}  // namespace stage_like_sim
