#include "ros_conversions.h"

#include <cmath>

namespace partial_map {

bool toGridMap(const nav_msgs::OccupancyGrid& msg, GridMap* grid, std::string* error) {
  const auto& info = msg.info;
  if (info.width == 0 || info.height == 0) {
    *error = "the map is empty (width or height is 0)";
    return false;
  }
  if (msg.data.size() != static_cast<std::size_t>(info.width) * info.height) {
    *error = "map data has " + std::to_string(msg.data.size()) + " cells, expected width*height = " +
             std::to_string(static_cast<std::size_t>(info.width) * info.height);
    return false;
  }
  if (!(info.resolution > 0.0f) || !std::isfinite(info.resolution)) {
    *error = "map resolution must be positive";
    return false;
  }
  const auto& q = info.origin.orientation;
  if (std::abs(q.x) > 1e-6 || std::abs(q.y) > 1e-6 || std::abs(q.z) > 1e-6) {
    *error = "rotated map origins are not supported";
    return false;
  }
  *grid = GridMap(static_cast<int>(info.width), static_cast<int>(info.height), info.resolution, info.origin.position.x,
                  info.origin.position.y, std::vector<int8_t>(msg.data.begin(), msg.data.end()));
  return true;
}

geometry_msgs::Point toPoint(const GridMap& grid, const Cell& c) {
  geometry_msgs::Point p;
  const Point2 w = grid.cellCenter(c);
  p.x = w.x;
  p.y = w.y;
  return p;
}

explore_msgs::Frontier toFrontierMsg(const GridMap& grid, const Frontier& f) {
  explore_msgs::Frontier m;
  m.id = f.id;
  m.cells.reserve(f.cells.size());
  for (const Cell& c : f.cells) m.cells.push_back(toPoint(grid, c));
  m.candidate = toPoint(grid, f.candidate);
  return m;
}

}  // namespace partial_map
