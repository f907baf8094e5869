#include "partial_map/visible_area_gain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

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

std::shared_ptr<const VisibleAreaGain::RayTable> VisibleAreaGain::rayTable(int rays, double resolution, double range) {
  static std::mutex mutex;
  static std::vector<std::shared_ptr<const RayTable>> tables;
  std::lock_guard<std::mutex> lock(mutex);
  for (const auto& t : tables)
    if (t->rays == rays && t->resolution == resolution && t->range == range) return t;
  auto t = std::make_shared<RayTable>();
  t->rays = rays;
  t->resolution = resolution;
  t->range = range;
  t->begin.reserve(rays + 1);
  for (int k = 0; k < rays; ++k) {
    t->begin.push_back(static_cast<std::int32_t>(t->dx.size()));
    // The same traversal as from any cell, done from (0, 0): the offsets are the cells.
    traverse(resolution, range, Cell{0, 0}, 2.0 * M_PI * (k + 0.5) / rays, [&](int x, int y) {
      t->dx.push_back(static_cast<std::int16_t>(x));
      t->dy.push_back(static_cast<std::int16_t>(y));
      return true;
    });
  }
  t->begin.push_back(static_cast<std::int32_t>(t->dx.size()));
  if (tables.size() >= 8) tables.erase(tables.begin());  // a process uses one or two parameter sets
  tables.push_back(t);
  return t;
}

double VisibleAreaGain::operator()(const GridMap& grid, const Cell& candidate, double enough) {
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
  // Offsets beyond int16 would need a range of 3000+ cells; such a table is not built.
  if (!table_ || table_->rays != rays || table_->resolution != res || table_->range != params_.range)
    table_ = params_.range / res < 30000.0 ? rayTable(rays, res, params_.range) : nullptr;
  const int w = grid.width(), h = grid.height();
  const int8_t* data = grid.data().data();
  unsigned* stamp = stamp_.data();
  const unsigned gen = generation_;
  int count = 0;
  bool done = false;
  // Rays stop at occupied cells and at the grid's border; unknown cells are counted once each.
  auto visit = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= w || y >= h) return false;
    const std::size_t i = static_cast<std::size_t>(y) * w + x;
    if (data[i] >= grid.occupiedThreshold()) return false;
    if (data[i] < 0 && stamp[i] != gen) {
      stamp[i] = gen;
      ++count;
      if (count * res * res >= enough) done = true;
    }
    return !done;
  };
  for (const Cell& s : sampleViewPositions(grid, candidate, params_)) {
    for (int k = 0; k < rays && !done; ++k) {
      if (table_) {
        for (std::int32_t j = table_->begin[k]; j < table_->begin[k + 1]; ++j)
          if (!visit(s.x + table_->dx[j], s.y + table_->dy[j])) break;
      } else {
        traverse(res, params_.range, s, 2.0 * M_PI * (k + 0.5) / rays, visit);
      }
    }
    if (done) break;
  }
  return count * res * res;
}

}  // namespace partial_map
