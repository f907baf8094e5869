#include "stage_like_sim/planning/astar_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace stage_like_sim {
namespace planning {

namespace {
constexpr double kSqrt2 = 1.4142135623730951;

struct OpenEntry {
  float f;
  float g;
  int32_t index;
  // Min-heap on f; among equal f prefer the deeper node (larger g), which cuts ties on open ground.
  bool operator<(const OpenEntry& o) const { return f > o.f || (f == o.f && g < o.g); }
};

inline double octile(int dx, int dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  return std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy);
}
}  // namespace

double AStarPlanner::cellWeight(const Costmap& cm, int index) const {
  const double c = cm.unknown[index] ? std::max<double>(params_.unknown_cost, cm.cost[index]) : cm.cost[index];
  return 1.0 + params_.cost_factor * std::min(c, double(kMaxInflatedCost)) / params_.neutral_cost;
}

PlanResult AStarPlanner::plan(const Costmap& cm, int sx, int sy, int gx, int gy) {
  PlanResult result;
  const GridGeometry& g = cm.geometry;
  if (!g.inBounds(sx, sy) || !g.inBounds(gx, gy)) return result;
  const int start = g.index(sx, sy), goal = g.index(gx, gy);
  if (cm.occupied[start] || cm.occupied[goal] || cm.cost[goal] >= kInscribed) return result;

  const std::size_t n = g.size();
  if (g_.size() != n) {
    g_.assign(n, 0.f);
    parent_.assign(n, -1);
    stamp_.assign(n, 0);
    closed_.assign(n, 0);
    generation_ = 0;
  }
  if (++generation_ == 0) {  // wrapped: stale stamps could alias
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  const uint32_t gen = generation_;
  const double escape_cells = params_.start_escape_radius / g.resolution;
  const double escape2 = escape_cells * escape_cells;

  auto passable = [&](int idx, int x, int y) {
    if (cm.cost[idx] < kInscribed) return true;
    if (cm.occupied[idx]) return false;
    const double dx = x - sx, dy = y - sy;
    return dx * dx + dy * dy <= escape2;
  };

  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  static const double kLen[8] = {1, 1, 1, 1, kSqrt2, kSqrt2, kSqrt2, kSqrt2};

  std::vector<OpenEntry> heap;
  heap.reserve(1024);
  g_[start] = 0.f;
  parent_[start] = -1;
  stamp_[start] = gen;
  closed_[start] = 0;
  heap.push_back({float(octile(gx - sx, gy - sy)), 0.f, start});

  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end());
    const OpenEntry cur = heap.back();
    heap.pop_back();
    const int ci = cur.index;
    if (closed_[ci] || cur.g > g_[ci]) continue;  // stale duplicate
    closed_[ci] = 1;
    ++result.expansions;
    if (ci == goal) break;
    const int cx = ci % g.width, cy = ci / g.width;
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (nx < 0 || ny < 0 || nx >= g.width || ny >= g.height) continue;
      const int ni = ny * g.width + nx;
      if (!passable(ni, nx, ny)) continue;
      // No corner cutting: a diagonal step needs both side cells passable.
      if (k >= 4 && (!passable(cy * g.width + nx, nx, cy) || !passable(ny * g.width + cx, cx, ny))) continue;
      const float ng = float(cur.g + kLen[k] * cellWeight(cm, ni));
      if (stamp_[ni] != gen) {
        stamp_[ni] = gen;
        closed_[ni] = 0;
      } else if (closed_[ni] || ng >= g_[ni]) {
        continue;
      }
      g_[ni] = ng;
      parent_[ni] = ci;
      heap.push_back({float(ng + octile(gx - nx, gy - ny)), ng, ni});
      std::push_heap(heap.begin(), heap.end());
    }
  }
  if (stamp_[goal] != gen || !closed_[goal]) return result;

  result.found = true;
  result.cost = g_[goal];
  for (int c = goal; c != -1; c = parent_[c]) result.cells.push_back(c);
  std::reverse(result.cells.begin(), result.cells.end());
  result.points.reserve(result.cells.size());
  for (int c : result.cells) result.points.push_back(g.cellCenter(c % g.width, c / g.width));
  return result;
}

}  // namespace planning
}  // namespace stage_like_sim
