// Geometry of a row-major 2-D grid (nav_msgs/OccupancyGrid layout: cell (0,0) at the origin corner,
// x along columns, y along rows, no rotation) and the world <-> cell conversions every planning
// component shares.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "stage_like_sim/geometry/pose2d.h"

namespace stage_like_sim {
namespace planning {

struct GridGeometry {
  int width = 0;
  int height = 0;
  double resolution = 0.1;  // metres per cell
  double origin_x = 0.0;    // world coordinates of the corner of cell (0, 0)
  double origin_y = 0.0;

  std::size_t size() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  bool inBounds(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  int index(int cx, int cy) const { return cy * width + cx; }
  // Cell containing a world point (floor, so points on a cell's lower edge belong to it).
  void worldToCell(double x, double y, int& cx, int& cy) const {
    cx = static_cast<int>(std::floor((x - origin_x) / resolution));
    cy = static_cast<int>(std::floor((y - origin_y) / resolution));
  }
  Point2D cellCenter(int cx, int cy) const {
    return {origin_x + (cx + 0.5) * resolution, origin_y + (cy + 0.5) * resolution};
  }
};

// ROS-free copy of a nav_msgs/OccupancyGrid: values 0..100, -1 unknown.
struct OccupancyGrid {
  GridGeometry geometry;
  std::vector<int8_t> data;
};

}  // namespace planning
}  // namespace stage_like_sim
