#include "partial_map/candidate_location.h"

#include <algorithm>
#include <deque>
#include <map>
#include <utility>

namespace partial_map {
namespace {

// Breadth-first search over the frontier's 8-adjacent cells; returns the farthest cell's index
// and fills the predecessor of every visited cell.
std::size_t farthestFrom(const std::vector<Cell>& cells, const std::map<std::pair<int, int>, std::size_t>& lookup,
                         std::size_t source, std::vector<long>* parent) {
  parent->assign(cells.size(), -2);
  std::deque<std::size_t> queue{source};
  (*parent)[source] = -1;
  std::size_t last = source;
  while (!queue.empty()) {
    const std::size_t i = queue.front();
    queue.pop_front();
    last = i;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        auto it = lookup.find({cells[i].x + dx, cells[i].y + dy});
        if (it == lookup.end() || (*parent)[it->second] != -2) continue;
        (*parent)[it->second] = static_cast<long>(i);
        queue.push_back(it->second);
      }
  }
  return last;  // BFS visits in order of hop distance, so the last one is a farthest cell
}

}  // namespace

// Thesis §4.2.2, Algorithm 3 (getMiddlePoint).
Cell middlePoint(const std::vector<Cell>& frontier_cells) {
  if (frontier_cells.empty()) return {};
  std::map<std::pair<int, int>, std::size_t> lookup;
  for (std::size_t i = 0; i < frontier_cells.size(); ++i) lookup[{frontier_cells[i].x, frontier_cells[i].y}] = i;
  std::vector<long> parent;
  const std::size_t end_a = farthestFrom(frontier_cells, lookup, 0, &parent);
  const std::size_t end_b = farthestFrom(frontier_cells, lookup, end_a, &parent);
  std::vector<std::size_t> chain;
  for (long i = static_cast<long>(end_b); i >= 0; i = parent[i]) chain.push_back(static_cast<std::size_t>(i));
  return frontier_cells[chain[chain.size() / 2]];
}

}  // namespace partial_map
