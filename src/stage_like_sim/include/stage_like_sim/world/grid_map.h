// The ground-truth occupancy grid: one byte per cell (1 = obstacle), the
// cell (0, 0) has its lower-left corner at `origin` in the world frame, x to
// the right, y up (REP 103). Everything outside the grid counts as obstacle
// for the robot, and as empty space for rays (they leave the world).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "stage_like_sim/geometry/grid_geometry.h"

namespace stage_like_sim {

class GridMap {
 public:
  GridMap() = default;
  GridMap(int width, int height, double resolution, Point2D origin)
      : geometry_{width, height, resolution, origin.x, origin.y}, cells_(static_cast<size_t>(width) * height, 0) {}

  const GridGeometry& geometry() const { return geometry_; }
  int width() const { return geometry_.width; }
  int height() const { return geometry_.height; }
  double resolution() const { return geometry_.resolution; }
  Point2D origin() const { return {geometry_.origin_x, geometry_.origin_y}; }
  bool inside(int ix, int iy) const { return geometry_.inBounds(ix, iy); }
  size_t index(int ix, int iy) const { return static_cast<size_t>(iy) * geometry_.width + ix; }
  bool occupied(int ix, int iy) const { return cells_[index(ix, iy)] != 0; }
  // Outside the grid is treated as an obstacle (the robot cannot leave the world).
  bool blocked(int ix, int iy) const { return !inside(ix, iy) || occupied(ix, iy); }
  void set(int ix, int iy, bool occ) { cells_[index(ix, iy)] = occ ? 1 : 0; }
  const std::vector<uint8_t>& cells() const { return cells_; }
  std::vector<uint8_t>& cells() { return cells_; }

  // World coordinates -> cell (floor), and the centre of a cell.
  int cellX(double x) const { return geometry_.cellX(x); }
  int cellY(double y) const { return geometry_.cellY(y); }
  Point2D cellCenter(int ix, int iy) const { return geometry_.cellCenter(ix, iy); }
  size_t occupiedCount() const {
    size_t n = 0;
    for (auto c : cells_) n += c != 0;
    return n;
  }

 private:
  GridGeometry geometry_{0, 0, 0.05, 0.0, 0.0};
  std::vector<uint8_t> cells_;
};

}  // namespace stage_like_sim
