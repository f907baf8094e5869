// The planner's ROS-free copy of a nav_msgs/OccupancyGrid (its geometry is the shared GridGeometry).
#pragma once

#include <cstdint>
#include <vector>

#include "stage_like_sim/geometry/grid_geometry.h"

namespace stage_like_sim {
namespace planning {

// ROS-free copy of a nav_msgs/OccupancyGrid: values 0..100, -1 unknown.
struct OccupancyGrid {
  GridGeometry geometry;
  std::vector<int8_t> data;
};

}  // namespace planning
}  // namespace stage_like_sim
