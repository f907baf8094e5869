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

nav_msgs::OccupancyGrid toOccupancyGrid(const GridMap& grid, const std::string& frame_id, const ros::Time& stamp) {
  nav_msgs::OccupancyGrid msg;
  msg.header.frame_id = frame_id;
  msg.header.stamp = stamp;
  msg.info.width = static_cast<std::uint32_t>(grid.width());
  msg.info.height = static_cast<std::uint32_t>(grid.height());
  msg.info.resolution = static_cast<float>(grid.resolution());
  msg.info.origin.position.x = grid.originX();
  msg.info.origin.position.y = grid.originY();
  msg.info.origin.orientation.w = 1.0;
  msg.data.assign(grid.data().begin(), grid.data().end());
  return msg;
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

explore_msgs::FrontierProperties toPropertiesMsg(const FrontierProperties& p, const std::string& dropped_reason) {
  explore_msgs::FrontierProperties m;
  m.frontier_id = p.frontier_id;
  m.cells = p.cells;
  m.size_m = p.size_m;
  m.straight_distance_m = p.straight_distance_m;
  m.path_distance_m = p.path_distance_m;
  m.unknown_cells = p.unknown_cells;
  m.unknown_pocket_cells = p.unknown_pocket_cells;
  m.clearance_m = p.clearance_m;
  m.footprint_reachable = p.footprint_reachable;
  m.visible_unknown_m2 = p.visible_unknown_m2;
  m.dropped_reason = dropped_reason;
  return m;
}

FrontierProperties fromPropertiesMsg(const explore_msgs::FrontierProperties& m) {
  FrontierProperties p;
  p.frontier_id = static_cast<int>(m.frontier_id);
  p.cells = static_cast<int>(m.cells);
  p.size_m = m.size_m;
  p.straight_distance_m = m.straight_distance_m;
  p.path_distance_m = m.path_distance_m;
  p.unknown_cells = static_cast<int>(m.unknown_cells);
  p.unknown_pocket_cells = static_cast<int>(m.unknown_pocket_cells);
  p.clearance_m = m.clearance_m;
  p.footprint_reachable = m.footprint_reachable;
  p.visible_unknown_m2 = m.visible_unknown_m2;
  return p;
}

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

geometry_msgs::Quaternion quaternionFromYaw(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(yaw / 2);
  q.w = std::cos(yaw / 2);
  return q;
}

Point2 toPoint2(const geometry_msgs::Point& p) { return {p.x, p.y}; }

geometry_msgs::Point toPointMsg(const Point2& p) {
  geometry_msgs::Point m;
  m.x = p.x;
  m.y = p.y;
  return m;
}

Pose2 toPose2(const geometry_msgs::Pose& p) { return Pose2{p.position.x, p.position.y, yawOf(p.orientation)}; }

GoalPose toGoalPose(const geometry_msgs::Pose& p, const std::string& frame_id) {
  GoalPose g;
  g.position = toPoint2(p.position);
  g.orientation = {p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w};
  g.frame_id = frame_id;
  return g;
}

geometry_msgs::Pose toPoseMsg(const GoalPose& g) {
  geometry_msgs::Pose p;
  p.position = toPointMsg(g.position);
  p.orientation.x = g.orientation.x;
  p.orientation.y = g.orientation.y;
  p.orientation.z = g.orientation.z;
  p.orientation.w = g.orientation.w;
  return p;
}

}  // namespace partial_map
