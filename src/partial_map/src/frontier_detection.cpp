#include "partial_map/frontier_detection.h"

#include <deque>

#include "partial_map/candidate_location.h"

namespace partial_map {

namespace {
const int kDx4[4] = {1, -1, 0, 0};
const int kDy4[4] = {0, 0, 1, -1};
}  // namespace

std::vector<uint8_t> reachableFreeCells(const GridMap& grid, const Cell& start) {
  std::vector<uint8_t> reach(grid.size(), 0);
  if (!grid.isFree(start)) return reach;
  std::deque<Cell> queue{start};
  reach[grid.index(start)] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (int k = 0; k < 4; ++k) {
      const Cell n{c.x + kDx4[k], c.y + kDy4[k]};
      if (!grid.isFree(n) || reach[grid.index(n)]) continue;
      reach[grid.index(n)] = 1;
      queue.push_back(n);
    }
  }
  return reach;
}

bool isEdgeCell(const GridMap& grid, int x, int y) {
  if (!grid.inBounds(x, y) || !grid.isFree(x, y)) return false;
  for (int k = 0; k < 4; ++k) {
    const int nx = x + kDx4[k], ny = y + kDy4[k];
    if (grid.inBounds(nx, ny) && grid.isUnknown(nx, ny)) return true;
  }
  return false;
}

// Thesis §4.2.1, Algorithm 2.
std::vector<Frontier> detectFrontiers(const GridMap& grid, const Cell& robot, const FrontierParams& params,
                                      const std::function<bool(const Cell&)>& excluded) {
  std::vector<Frontier> frontiers;
  if (!grid.isFree(robot)) return frontiers;
  const std::vector<uint8_t> reach = reachableFreeCells(grid, robot);
  // E' = reachable edge cells (findEdgeCells + isReachable), minus blacklisted ones.
  std::vector<uint8_t> edge(grid.size(), 0);
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      const std::size_t i = grid.index(x, y);
      if (reach[i] && isEdgeCell(grid, x, y) && !(excluded && excluded({x, y}))) edge[i] = 1;
    }
  // createFrontiers: connected components of 8-adjacent edge cells.
  std::vector<uint8_t> seen(grid.size(), 0);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!edge[i] || seen[i]) continue;
    Frontier f;
    std::deque<Cell> queue{grid.cellOf(i)};
    seen[i] = 1;
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      f.cells.push_back(c);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell n{c.x + dx, c.y + dy};
          if (!grid.inBounds(n)) continue;
          const std::size_t j = grid.index(n);
          if (!edge[j] || seen[j]) continue;
          seen[j] = 1;
          queue.push_back(n);
        }
    }
    if (static_cast<int>(f.cells.size()) < params.min_size) continue;
    f.id = static_cast<int>(frontiers.size());
    f.candidate = middlePoint(f.cells);
    frontiers.push_back(std::move(f));
  }
  return frontiers;
}

}  // namespace partial_map
