#include "partial_map/visible_area_gain.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace partial_map {

std::vector<Cell> sampleViewPositions(const GridMap& grid, const Cell& candidate, const VisibleAreaParams& p) {
  std::vector<Cell> out;
  if (grid.isFree(candidate)) out.push_back(candidate);
  const int ring = std::max(0, p.num_samples - 1);
  const Point2 c = grid.cellCenter(candidate);
  for (int k = 0; k < ring; ++k) {
    const double a = 2.0 * M_PI * k / ring;
    Cell s;
    if (!grid.worldToCell(c.x + p.sample_radius * std::cos(a), c.y + p.sample_radius * std::sin(a), &s)) continue;
    if (grid.isFree(s) && std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}

// Exact grid traversal (Amanatides & Woo) from the cell centre, up to the laser range.
void VisibleAreaGain::castRay(const GridMap& grid, const Cell& from, double angle, int* count) {
  const double res = grid.resolution();
  const double dx = std::cos(angle), dy = std::sin(angle);
  int x = from.x, y = from.y;
  const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  // Distances along the ray [m] to the next vertical / horizontal cell boundary (start at the centre).
  double t_max_x = std::abs(dx) < 1e-12 ? inf : 0.5 * res / std::abs(dx);
  double t_max_y = std::abs(dy) < 1e-12 ? inf : 0.5 * res / std::abs(dy);
  const double t_dx = std::abs(dx) < 1e-12 ? inf : res / std::abs(dx);
  const double t_dy = std::abs(dy) < 1e-12 ? inf : res / std::abs(dy);
  while (true) {
    double t;
    if (t_max_x < t_max_y) {
      t = t_max_x;
      t_max_x += t_dx;
      x += step_x;
    } else {
      t = t_max_y;
      t_max_y += t_dy;
      y += step_y;
    }
    if (t > params_.range || !grid.inBounds(x, y)) return;
    if (grid.isOccupied(x, y)) return;
    if (grid.isUnknown(x, y)) {
      const std::size_t i = grid.index(x, y);
      if (stamp_[i] != generation_) {
        stamp_[i] = generation_;
        ++*count;
      }
    }
  }
}

double VisibleAreaGain::operator()(const GridMap& grid, const Cell& candidate) {
  if (stamp_.size() != grid.size()) {
    stamp_.assign(grid.size(), 0);
    generation_ = 0;
  }
  if (++generation_ == 0) {  // wrapped: clear once every 2^32 evaluations
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  const double res = grid.resolution();
  const int rays = params_.num_rays > 0 ? params_.num_rays
                                        : std::max(8, static_cast<int>(std::ceil(2.0 * M_PI * params_.range / res)));
  int count = 0;
  for (const Cell& s : sampleViewPositions(grid, candidate, params_))
    for (int k = 0; k < rays; ++k) castRay(grid, s, 2.0 * M_PI * (k + 0.5) / rays, &count);
  return count * res * res;
}

}  // namespace partial_map
