#include "stage_like_sim/planning/costmap.h"

#include <algorithm>
#include <cmath>

namespace stage_like_sim {
namespace planning {

bool Costmap::contains(const Point2D& p, double margin) const {
  const GridGeometry& g = geometry;
  return p.x >= g.origin_x + margin && p.y >= g.origin_y + margin &&
         p.x <= g.origin_x + g.width * g.resolution - margin && p.y <= g.origin_y + g.height * g.resolution - margin;
}

Costmap Costmap::grownToInclude(const std::vector<Point2D>& points, double margin) const {
  const GridGeometry& g = geometry;
  double min_x = g.origin_x, min_y = g.origin_y;
  double max_x = g.origin_x + g.width * g.resolution, max_y = g.origin_y + g.height * g.resolution;
  for (const Point2D& p : points) {
    min_x = std::min(min_x, p.x - margin);
    min_y = std::min(min_y, p.y - margin);
    max_x = std::max(max_x, p.x + margin);
    max_y = std::max(max_y, p.y + margin);
  }
  // Grow by whole cells so the old cells keep their exact positions.
  const int pad_left = static_cast<int>(std::ceil((g.origin_x - min_x) / g.resolution - 1e-9));
  const int pad_bottom = static_cast<int>(std::ceil((g.origin_y - min_y) / g.resolution - 1e-9));
  const int pad_right =
      static_cast<int>(std::ceil((max_x - (g.origin_x + g.width * g.resolution)) / g.resolution - 1e-9));
  const int pad_top =
      static_cast<int>(std::ceil((max_y - (g.origin_y + g.height * g.resolution)) / g.resolution - 1e-9));
  Costmap out;
  out.geometry = g;
  out.geometry.width = g.width + pad_left + pad_right;
  out.geometry.height = g.height + pad_bottom + pad_top;
  out.geometry.origin_x = g.origin_x - pad_left * g.resolution;
  out.geometry.origin_y = g.origin_y - pad_bottom * g.resolution;
  out.cost.assign(out.geometry.size(), kFreeSpace);
  out.occupied.assign(out.geometry.size(), 0);
  out.unknown.assign(out.geometry.size(), 1);
  for (int y = 0; y < g.height; ++y) {
    const int src = g.index(0, y);
    const int dst = out.geometry.index(pad_left, y + pad_bottom);
    std::copy_n(cost.begin() + src, g.width, out.cost.begin() + dst);
    std::copy_n(occupied.begin() + src, g.width, out.occupied.begin() + dst);
    std::copy_n(unknown.begin() + src, g.width, out.unknown.begin() + dst);
  }
  return out;
}

std::vector<int8_t> costmapToOccupancyValues(const Costmap& cm) {
  std::vector<int8_t> out(cm.cost.size());
  for (std::size_t i = 0; i < cm.cost.size(); ++i) {
    const int c = cm.cost[i];
    if (c == kLethal) out[i] = 100;
    else if (c == kInscribed) out[i] = 99;
    else if (cm.unknown[i]) out[i] = -1;
    else if (c == kFreeSpace) out[i] = 0;
    else out[i] = static_cast<int8_t>(1 + (97 * (c - 1)) / 251);
  }
  return out;
}

}  // namespace planning
}  // namespace stage_like_sim
