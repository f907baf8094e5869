#include "stage_like_sim/slam/laser_scan.h"

#include <cmath>

namespace stage_like_sim {
namespace slam {

std::vector<ScanPoint> scanToPoints(const LaserScan2D& scan, double max_usable_range) {
  std::vector<ScanPoint> points;
  if (!(scan.range_max > 0.0) || !std::isfinite(scan.range_max)) return points;
  const double usable = (max_usable_range > 0.0 && max_usable_range < scan.range_max)
                            ? max_usable_range : scan.range_max;
  // A reading this close to range_max is the sensor's "nothing seen" value, not a wall.
  const double max_range_tolerance = 1e-3 * scan.range_max;
  points.reserve(scan.ranges.size());
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (std::isnan(r) || r < 0.0 || r < scan.range_min) continue;
    const double angle = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    ScanPoint p;
    double length = r;
    if (std::isinf(r) || r >= scan.range_max - max_range_tolerance || r > usable) {
      p.hit = false;
      length = usable;
    }
    p.x = length * std::cos(angle);
    p.y = length * std::sin(angle);
    points.push_back(p);
  }
  return points;
}

}  // namespace slam
}  // namespace stage_like_sim
