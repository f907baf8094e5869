// When a sensor of a given rate fires on the simulation's fixed physics step: at the first step at or
// after k / rate, k = 1, 2, ... (Stage fires its sensors on the update interval the same way).
#pragma once
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace stage_like_sim {

class SensorSchedule {
 public:
  explicit SensorSchedule(double rate) : rate_(rate) {
    if (!(rate > 0)) throw std::invalid_argument("SensorSchedule: rate must be positive");
  }

  // True when the sensor fires at simulated time t (called once per step, t increasing). The due time
  // is computed from the count of periods, never accumulated: adding 1/rate tens of thousands of
  // times drifts past any tolerance (20 Hz odometry on 100 Hz physics slipped from 2684.50 s to
  // 2684.51 s, and lockstep's consumers, which look transforms up at the scan's exact stamp, lost
  // the robot's pose for the rest of the run).
  bool due(double t) {
    constexpr double kEps = 1e-9;
    if (t + kEps < static_cast<double>(periods_ + 1) / rate_) return false;
    // Periods elapsed by t: when the rate is above the physics rate the sensor fires once per step.
    periods_ = static_cast<std::uint64_t>(std::floor((t + kEps) * rate_));
    return true;
  }

 private:
  double rate_;
  std::uint64_t periods_ = 0;
};

}  // namespace stage_like_sim
