// A goal as the navigator sends it to the planner, without ROS: a position in a frame and the
// heading as the quaternion it came with. The quaternion is kept as it is (not reduced to a yaw)
// so a goal reaches move_base bit for bit as the exploration node chose it (thesis §5.3).
#pragma once
#include <string>

#include "partial_map/grid_map.h"

namespace partial_map {

struct Quaternion {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};

struct GoalPose {
  Point2 position;
  Quaternion orientation;
  std::string frame_id;
};

}  // namespace partial_map
