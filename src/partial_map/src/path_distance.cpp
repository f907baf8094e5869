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

// Two raster passes of the 3x3 chamfer mask: the exact shortest distance in the 8-connected graph
// with steps of 1 and sqrt(2) cells (what a Dijkstra from every occupied cell gives), in linear time.
std::vector<double> obstacleDistance(const GridMap& grid, double cap) {
  const int w = grid.width(), h = grid.height();
  const double res = grid.resolution(), diag = res * kDiag;
  std::vector<double> d(grid.size(), cap);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const Cell c = grid.cellOf(i);
    if (grid.isOccupied(c.x, c.y)) d[i] = 0.0;
  }
  auto relax = [&](std::size_t i, int x, int y, double step) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    const double v = d[static_cast<std::size_t>(y) * w + x] + step;
    if (v < d[i]) d[i] = v;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      relax(i, x - 1, y, res);
      relax(i, x - 1, y - 1, diag);
      relax(i, x, y - 1, res);
      relax(i, x + 1, y - 1, diag);
    }
  for (int y = h - 1; y >= 0; --y)
    for (int x = w - 1; x >= 0; --x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      relax(i, x + 1, y, res);
      relax(i, x + 1, y + 1, diag);
      relax(i, x, y + 1, res);
      relax(i, x - 1, y + 1, diag);
    }
  return d;
}

PathDistanceField PathDistanceField::reachOnly(const GridMap& grid, const Cell& start, const CostmapParams& p) {
  PathDistanceField f;
  f.width_ = grid.width();
  f.height_ = grid.height();
  f.obstacle_ = obstacleDistance(grid, p.inflation_radius + grid.resolution());
  f.dist_.assign(grid.size(), kUnreachable);
  if (grid.isFree(start)) {
    std::vector<std::size_t> stack{grid.index(start)};
    f.dist_[grid.index(start)] = 0.0;
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    while (!stack.empty()) {
      const Cell c = grid.cellOf(stack.back());
      stack.pop_back();
      for (int k = 0; k < 4; ++k) {
        const Cell n{c.x + dx[k], c.y + dy[k]};
        if (!grid.isFree(n) || f.dist_[grid.index(n)] == 0.0) continue;
        f.dist_[grid.index(n)] = 0.0;
        stack.push_back(grid.index(n));
      }
    }
  }
  f.length_ = f.dist_;
  return f;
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
