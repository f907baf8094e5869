// Wall-clock helpers of the navigator's ROS adapters. In lockstep (doc/interfaces.md) simulated time stands
// still until the navigator answers its step, so every wait there is measured in wall time.
#pragma once
#include <chrono>
#include <functional>
#include <thread>

#include <ros/ros.h>

namespace partial_map {

inline double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Polls `ready` for at most `seconds` of wall time (a ros::Duration wait would never end).
inline bool waitWall(const std::function<bool()>& ready, double seconds) {
  const double deadline = wallNow() + seconds;
  while (!ready()) {
    if (!ros::ok() || wallNow() > deadline) return ready();
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

}  // namespace partial_map
