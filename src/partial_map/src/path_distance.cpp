#include "partial_map/path_distance.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

namespace partial_map {

namespace {
using QueueItem = std::pair<double, std::size_t>;
using MinQueue = std::priority_queue<QueueItem, std::vector<QueueItem>, std::greater<QueueItem>>;
const double kDiag = std::sqrt(2.0);
}  // namespace

std::vector<double> obstacleDistance(const GridMap& grid, double cap) {
  std::vector<double> d(grid.size(), cap);
  MinQueue queue;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const Cell c = grid.cellOf(i);
    if (grid.isOccupied(c.x, c.y)) {
      d[i] = 0.0;
      queue.push({0.0, i});
    }
  }
  const double res = grid.resolution();
  while (!queue.empty()) {
    const auto [di, i] = queue.top();
    queue.pop();
    if (di > d[i]) continue;
    const Cell c = grid.cellOf(i);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Cell n{c.x + dx, c.y + dy};
        if (!grid.inBounds(n)) continue;
        const double nd = di + res * ((dx != 0 && dy != 0) ? kDiag : 1.0);
        const std::size_t j = grid.index(n);
        if (nd < d[j]) {
          d[j] = nd;
          queue.push({nd, j});
        }
      }
  }
  return d;
}

PathDistanceField::PathDistanceField(const GridMap& grid, const Cell& start, const CostmapParams& p)
    : width_(grid.width()), height_(grid.height()), dist_(grid.size(), kUnreachable), length_(grid.size(), kUnreachable) {
  obstacle_ = obstacleDistance(grid, p.inflation_radius + grid.resolution());
  if (!grid.isFree(start)) return;
  const std::vector<double>& obstacle = obstacle_;
  const double band = std::max(1e-9, p.inflation_radius - p.robot_radius);
  // Costmap-like multiplier of the cell entered: lethal inside the robot radius, decaying linearly.
  auto factor = [&](std::size_t i) {
    const double od = obstacle[i];
    if (od < p.robot_radius) return p.lethal_factor;
    if (od < p.inflation_radius) return 1.0 + p.inflation_factor * (p.inflation_radius - od) / band;
    return 1.0;
  };
  const double res = grid.resolution();
  MinQueue queue;
  dist_[grid.index(start)] = 0.0;
  length_[grid.index(start)] = 0.0;
  queue.push({0.0, grid.index(start)});
  while (!queue.empty()) {
    const auto [di, i] = queue.top();
    queue.pop();
    if (di > dist_[i]) continue;
    const Cell c = grid.cellOf(i);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Cell n{c.x + dx, c.y + dy};
        if (!grid.isFree(n)) continue;
        // No corner cutting between two non-free cells.
        if (dx != 0 && dy != 0 && (!grid.isFree(Cell{c.x + dx, c.y}) || !grid.isFree(Cell{c.x, c.y + dy}))) continue;
        const std::size_t j = grid.index(n);
        const double step = res * ((dx != 0 && dy != 0) ? kDiag : 1.0);
        const double nd = di + step * factor(j);
        if (nd < dist_[j]) {
          dist_[j] = nd;
          length_[j] = length_[i] + step;
          queue.push({nd, j});
        }
      }
  }
}

double PathDistanceField::distanceTo(const Cell& c) const {
  if (c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) return kUnreachable;
  return dist_[static_cast<std::size_t>(c.y) * width_ + c.x];
}

double PathDistanceField::lengthTo(const Cell& c) const {
  if (c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) return kUnreachable;
  return length_[static_cast<std::size_t>(c.y) * width_ + c.x];
}

double PathDistanceField::clearanceAt(const Cell& c) const {
  if (c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) return 0.0;
  return obstacle_[static_cast<std::size_t>(c.y) * width_ + c.x];
}

}  // namespace partial_map
