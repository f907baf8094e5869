// A ROS-free occupancy grid (the nav_msgs/OccupancyGrid layout: row-major, row 0 at the bottom,
// -1 unknown, 0..100 occupancy) with the cell classification every exploration step shares.
#pragma once
#include <cstdint>
#include <vector>

namespace partial_map {

struct Cell {
  int x = 0;
  int y = 0;
  bool operator==(const Cell& o) const { return x == o.x && y == o.y; }
  bool operator!=(const Cell& o) const { return !(*this == o); }
};

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

struct Pose2 {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

class GridMap {
 public:
  GridMap() = default;
  // origin = map-frame position of the outer corner of cell (0, 0); the grid is axis-aligned.
  GridMap(int width, int height, double resolution, double origin_x, double origin_y,
          std::vector<int8_t> data, int occupied_threshold = 50);
  // A grid with every cell set to `value`.
  static GridMap filled(int width, int height, double resolution, int8_t value);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  double originX() const { return origin_x_; }
  double originY() const { return origin_y_; }
  const std::vector<int8_t>& data() const { return data_; }
  std::size_t size() const { return data_.size(); }
  bool empty() const { return data_.empty(); }

  bool inBounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool inBounds(const Cell& c) const { return inBounds(c.x, c.y); }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
  std::size_t index(const Cell& c) const { return index(c.x, c.y); }
  Cell cellOf(std::size_t i) const { return {static_cast<int>(i % width_), static_cast<int>(i / width_)}; }

  int8_t value(int x, int y) const { return data_[index(x, y)]; }
  void set(int x, int y, int8_t v) { data_[index(x, y)] = v; }
  // Free: known and below the occupancy threshold; occupied: at or above it; unknown: -1.
  bool isUnknown(int x, int y) const { return value(x, y) < 0; }
  bool isOccupied(int x, int y) const { return value(x, y) >= occupied_threshold_; }
  bool isFree(int x, int y) const {
    const int8_t v = value(x, y);
    return v >= 0 && v < occupied_threshold_;
  }
  bool isFree(const Cell& c) const { return inBounds(c) && isFree(c.x, c.y); }
  int occupiedThreshold() const { return occupied_threshold_; }

  // Map frame [m] -> cell; false when outside the grid.
  bool worldToCell(double wx, double wy, Cell* cell) const;
  // Centre of a cell in the map frame [m].
  Point2 cellCenter(const Cell& c) const;

  // Nearest free cell to `from` within `max_radius_cells` (breadth-first over the square rings),
  // used when the robot's own cell reads occupied/unknown because of SLAM noise.
  bool nearestFreeCell(const Cell& from, int max_radius_cells, Cell* out) const;

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.1;
  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
  std::vector<int8_t> data_;
  int occupied_threshold_ = 50;
};

}  // namespace partial_map
