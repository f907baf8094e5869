// A ROS-free planar laser scan and its conversion to beam endpoints, with the
// classification the beam model needs: a return (hit), a max-range reading
// (no return: clears space, marks nothing) or an invalid reading (dropped).
#pragma once

#include <vector>

namespace stage_like_sim {
namespace slam {

// Mirrors the fields of sensor_msgs/LaserScan that mapping uses.
struct LaserScan2D {
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_min = 0.0;
  double range_max = 0.0;
  std::vector<float> ranges;
};

// A beam endpoint in the laser frame [m].
struct ScanPoint {
  double x = 0.0;
  double y = 0.0;
  bool hit = true;  // false: no return within range; the endpoint is where clearing stops
};

// Converts the scan to endpoints in the laser frame.
// - NaN, negative or below range_min: invalid, dropped.
// - +Inf or >= range_max (REP 117 "no return"): a max-range point at range_max.
// - beyond max_usable_range (when 0 < max_usable_range < range_max, like gmapping's maxUrange):
//   a max-range point truncated at max_usable_range, so far uncertain returns only clear space.
std::vector<ScanPoint> scanToPoints(const LaserScan2D& scan, double max_usable_range = 0.0);

}  // namespace slam
}  // namespace stage_like_sim
