// The ground-truth occupancy grid: one byte per cell (1 = obstacle), the
// cell (0, 0) has its lower-left corner at `origin` in the world frame, x to
// the right, y up (REP 103). Everything outside the grid counts as obstacle
// for the robot, and as empty space for rays (they leave the world).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "stage_like_sim/geometry/pose2d.h"

namespace stage_like_sim {

class GridMap {
 public:
  GridMap() = default;
  GridMap(int width, int height, double resolution, Point2D origin)
      : width_(width), height_(height), resolution_(resolution), origin_(origin),
        cells_(static_cast<size_t>(width) * height, 0) {}

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  Point2D origin() const { return origin_; }
  bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  size_t index(int ix, int iy) const { return static_cast<size_t>(iy) * width_ + ix; }
  bool occupied(int ix, int iy) const { return cells_[index(ix, iy)] != 0; }
  // Outside the grid is treated as an obstacle (the robot cannot leave the world).
  bool blocked(int ix, int iy) const { return !inside(ix, iy) || occupied(ix, iy); }
  void set(int ix, int iy, bool occ) { cells_[index(ix, iy)] = occ ? 1 : 0; }
  const std::vector<uint8_t>& cells() const { return cells_; }
  std::vector<uint8_t>& cells() { return cells_; }

  // World coordinates -> cell (floor), and the centre of a cell.
  int cellX(double x) const { return static_cast<int>(std::floor((x - origin_.x) / resolution_)); }
  int cellY(double y) const { return static_cast<int>(std::floor((y - origin_.y) / resolution_)); }
  Point2D cellCenter(int ix, int iy) const {
    return {origin_.x + (ix + 0.5) * resolution_, origin_.y + (iy + 0.5) * resolution_};
  }
  size_t occupiedCount() const {
    size_t n = 0;
    for (auto c : cells_) n += c != 0;
    return n;
  }

 private:
  int width_ = 0, height_ = 0;
  double resolution_ = 0.05;
  Point2D origin_;
  std::vector<uint8_t> cells_;
};

}  // namespace stage_like_sim
