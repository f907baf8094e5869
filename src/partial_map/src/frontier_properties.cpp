#include "partial_map/frontier_properties.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_set>

#include "partial_map/visible_area_gain.h"

namespace partial_map {

namespace {
const int kDx4[4] = {1, -1, 0, 0};
const int kDy4[4] = {0, 0, 1, -1};
}  // namespace

FootprintReach::FootprintReach(const GridMap& grid, const Cell& start, double robot_radius, double escape_radius)
    : width_(grid.width()), height_(grid.height()), centre_(grid.size(), 0), edge_(grid.size(), 0) {
  if (!grid.isFree(start)) return;
  const double res = grid.resolution();
  const Point2 s = grid.cellCenter(start);
  // The planner's inscribed test: no occupied cell's square within robot_radius of the centre.
  // Offsets (in cells) of the squares that close, scanned per cell: cheaper than a distance
  // transform of the whole grid, since only the free cells the search visits are asked.
  std::vector<Cell> disc;
  const int k = static_cast<int>(std::ceil(robot_radius / res)) + 1;
  for (int dy = -k; dy <= k; ++dy)
    for (int dx = -k; dx <= k; ++dx) {
      const double ex = std::max(0.0, std::abs(dx) - 0.5), ey = std::max(0.0, std::abs(dy) - 0.5);
      if (std::hypot(ex, ey) * res <= robot_radius) disc.push_back({dx, dy});
    }
  std::vector<int8_t> memo(grid.size(), -1);
  auto passable = [&](const Cell& c) {
    if (!grid.isFree(c)) return false;
    int8_t& m = memo[grid.index(c)];
    if (m < 0) {
      m = 1;
      for (const Cell& o : disc) {
        const int x = c.x + o.x, y = c.y + o.y;
        if (grid.inBounds(x, y) && grid.isOccupied(x, y)) {
          m = 0;
          break;
        }
      }
      const Point2 p = grid.cellCenter(c);
      if (!m && std::hypot(p.x - s.x, p.y - s.y) <= escape_radius) m = 1;
    }
    return m == 1;
  };
  std::deque<Cell> queue{start};
  centre_[grid.index(start)] = 1;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Cell n{c.x + dx, c.y + dy};
        if (!grid.inBounds(n) || centre_[grid.index(n)] || !passable(n)) continue;
        if (dx != 0 && dy != 0 && (!passable(Cell{c.x + dx, c.y}) || !passable(Cell{c.x, c.y + dy}))) continue;
        centre_[grid.index(n)] = 1;
        queue.push_back(n);
        if (confined_) {
          const Point2 p = grid.cellCenter(n);
          confined_ = std::hypot(p.x - s.x, p.y - s.y) <= escape_radius;
        }
      }
  }
  // The disc itself: free cells whose centre lies within robot_radius + half a cell of a centre it
  // can stand on. Stamped from the border of the standable set only (inner cells add nothing).
  const double cover = robot_radius + 0.5 * res;
  const int kc = static_cast<int>(std::floor(cover / res + 1e-9));
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const std::size_t i = grid.index(x, y);
      if (!centre_[i]) continue;
      edge_[i] = 1;
      bool border = false;
      for (int j = 0; j < 4 && !border; ++j) {
        const Cell n{x + kDx4[j], y + kDy4[j]};
        border = !grid.inBounds(n) || !centre_[grid.index(n)];
      }
      if (!border) continue;
      for (int dy = -kc; dy <= kc; ++dy)
        for (int dx = -kc; dx <= kc; ++dx) {
          if (std::hypot(dx, dy) * res > cover + 1e-9) continue;
          const Cell n{x + dx, y + dy};
          if (grid.isFree(n)) edge_[grid.index(n)] = 1;
        }
    }
}

bool FootprintReach::standable(const Cell& c) const {
  return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_ && centre_[static_cast<std::size_t>(c.y) * width_ + c.x];
}

bool FootprintReach::touches(const Cell& c) const {
  return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_ && edge_[static_cast<std::size_t>(c.y) * width_ + c.x];
}

void unknownBehind(const GridMap& grid, const std::vector<Cell>& cells, int cap, int* adjacent, int* pocket) {
  std::unordered_set<std::size_t> seen;
  std::deque<Cell> queue;
  for (const Cell& c : cells)
    for (int k = 0; k < 4; ++k) {
      const Cell n{c.x + kDx4[k], c.y + kDy4[k]};
      if (!grid.inBounds(n) || !grid.isUnknown(n.x, n.y) || !seen.insert(grid.index(n)).second) continue;
      queue.push_back(n);
    }
  *adjacent = static_cast<int>(seen.size());
  while (!queue.empty() && static_cast<int>(seen.size()) < cap) {
    const Cell c = queue.front();
    queue.pop_front();
    for (int k = 0; k < 4 && static_cast<int>(seen.size()) < cap; ++k) {
      const Cell n{c.x + kDx4[k], c.y + kDy4[k]};
      if (!grid.inBounds(n) || !grid.isUnknown(n.x, n.y) || !seen.insert(grid.index(n)).second) continue;
      queue.push_back(n);
    }
  }
  *pocket = std::min(cap, static_cast<int>(seen.size()));
}

std::vector<FrontierProperties> describeFrontiers(const GridMap& grid, const Cell& robot,
                                                  const std::vector<Frontier>& frontiers,
                                                  const PathDistanceField& distances, const FootprintReach& reach,
                                                  bool with_visible_area, double laser_range) {
  std::vector<FrontierProperties> out;
  out.reserve(frontiers.size());
  VisibleAreaParams view;
  view.range = laser_range;
  view.num_samples = 1;  // the candidate alone: where the robot will stand
  VisibleAreaGain visible(view);
  const Point2 r = grid.cellCenter(robot);
  for (const Frontier& f : frontiers) {
    FrontierProperties p;
    p.frontier_id = f.id;
    p.cells = static_cast<int>(f.cells.size());
    p.size_m = p.cells * grid.resolution();
    const Point2 c = grid.cellCenter(f.candidate);
    p.straight_distance_m = std::hypot(c.x - r.x, c.y - r.y);
    const double length = distances.lengthTo(f.candidate);
    p.path_distance_m = std::isfinite(length) ? length : -1.0;
    unknownBehind(grid, f.cells, kPocketCap, &p.unknown_cells, &p.unknown_pocket_cells);
    p.footprint_reachable = false;
    for (const Cell& cell : f.cells) {
      p.clearance_m = std::max(p.clearance_m, distances.clearanceAt(cell));
      if (reach.touches(cell)) p.footprint_reachable = true;
    }
    if (with_visible_area) p.visible_unknown_m2 = visible(grid, f.candidate);
    out.push_back(p);
  }
  return out;
}

}  // namespace partial_map
