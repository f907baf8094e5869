#include "partial_map/grid_map.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace partial_map {

GridMap::GridMap(int width, int height, double resolution, double origin_x, double origin_y,
                 std::vector<int8_t> data, int occupied_threshold)
    : width_(width), height_(height), resolution_(resolution), origin_x_(origin_x), origin_y_(origin_y),
      data_(std::move(data)), occupied_threshold_(occupied_threshold) {
  if (width < 0 || height < 0 || data_.size() != static_cast<std::size_t>(width) * height)
    throw std::invalid_argument("GridMap: data size " + std::to_string(data_.size()) + " != width*height " +
                                std::to_string(width) + "x" + std::to_string(height));
  if (!(resolution > 0.0)) throw std::invalid_argument("GridMap: resolution must be > 0");
}

GridMap GridMap::filled(int width, int height, double resolution, int8_t value) {
  return GridMap(width, height, resolution, 0.0, 0.0,
                 std::vector<int8_t>(static_cast<std::size_t>(width) * height, value));
}

bool GridMap::worldToCell(double wx, double wy, Cell* cell) const {
  const int x = static_cast<int>(std::floor((wx - origin_x_) / resolution_));
  const int y = static_cast<int>(std::floor((wy - origin_y_) / resolution_));
  if (!inBounds(x, y)) return false;
  *cell = {x, y};
  return true;
}

Point2 GridMap::cellCenter(const Cell& c) const {
  return {origin_x_ + (c.x + 0.5) * resolution_, origin_y_ + (c.y + 0.5) * resolution_};
}

bool GridMap::nearestFreeCell(const Cell& from, int max_radius_cells, Cell* out) const {
  // Rings of growing Chebyshev radius; within a ring the Euclidean-nearest free cell wins.
  for (int r = 0; r <= max_radius_cells; ++r) {
    bool found = false;
    int best_d2 = 0;
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
        const Cell c{from.x + dx, from.y + dy};
        if (!isFree(c)) continue;
        const int d2 = dx * dx + dy * dy;
        if (!found || d2 < best_d2) {
          found = true;
          best_d2 = d2;
          *out = c;
        }
      }
    }
    if (found) return true;
  }
  return false;
}

}  // namespace partial_map
