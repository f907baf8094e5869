// Geometry of a row-major, axis-aligned 2-D grid (nav_msgs/OccupancyGrid layout: cell (0, 0) has its
// lower-left corner at the origin, x along columns, y along rows, no rotation): the world <-> cell
// conversions and the exact point-to-cell distance the simulator's ground-truth grid and the
// planner's costmap share.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "stage_like_sim/geometry/pose2d.h"

namespace stage_like_sim {

struct GridGeometry {
  int width = 0;
  int height = 0;
  double resolution = 0.1;  // metres per cell
  double origin_x = 0.0;    // world coordinates of the corner of cell (0, 0)
  double origin_y = 0.0;

  std::size_t size() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  bool inBounds(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  int index(int cx, int cy) const { return cy * width + cx; }
  // Cell containing a world coordinate (floor, so points on a cell's lower edge belong to it).
  int cellX(double x) const { return static_cast<int>(std::floor((x - origin_x) / resolution)); }
  int cellY(double y) const { return static_cast<int>(std::floor((y - origin_y) / resolution)); }
  void worldToCell(double x, double y, int& cx, int& cy) const {
    cx = cellX(x);
    cy = cellY(y);
  }
  Point2D cellCenter(int cx, int cy) const {
    return {origin_x + (cx + 0.5) * resolution, origin_y + (cy + 0.5) * resolution};
  }
};

// Per-axis gap (m) from a point to the axis-aligned square of cell (cx, cy); (0, 0) inside it.
// A disc of radius r centred at p overlaps the square with positive area iff |gap| < r.
inline Point2D pointToCellGap(const GridGeometry& g, const Point2D& p, int cx, int cy) {
  const double x0 = g.origin_x + cx * g.resolution, y0 = g.origin_y + cy * g.resolution;
  return {std::max({x0 - p.x, 0.0, p.x - (x0 + g.resolution)}), std::max({y0 - p.y, 0.0, p.y - (y0 + g.resolution)})};
}

// Distance (m) from a point to the nearest point of the square of cell (cx, cy); 0 inside it.
// The exact clearance between a disc centre and a grid obstacle.
inline double pointToCellDistance(const GridGeometry& g, const Point2D& p, int cx, int cy) {
  const Point2D gap = pointToCellGap(g, p, cx, cy);
  return std::hypot(gap.x, gap.y);
}

}  // namespace stage_like_sim
