#include "partial_map/map_alignment.h"

#include <cmath>
#include <utility>

#include "partial_map/path_distance.h"

namespace partial_map {

MapAlignmentMeter::MapAlignmentMeter(GridMap truth, const Pose2& start) : truth_(std::move(truth)), start_(start) {}

MapAlignment MapAlignmentMeter::measure(const GridMap& map) const {
  MapAlignment out;
  if (map.empty() || truth_.empty()) return out;
  const double one = map.resolution() + 1e-6, two = 2.0 * map.resolution() + 1e-6;
  // Computed per call (once per episode, at the end): a large building's truth at 0.05 m is a few
  // million cells and a distance field kept for the whole run would be memory spent for one read.
  const std::vector<double> d = obstacleDistance(truth_, two + truth_.resolution());
  const double c = std::cos(start_.yaw), s = std::sin(start_.yaw);
  std::size_t aligned1 = 0, aligned2 = 0;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const Cell cell = map.cellOf(i);
    if (!map.isOccupied(cell.x, cell.y)) continue;
    ++out.occupied_cells;
    const Point2 m = map.cellCenter(cell);
    Cell t;
    if (!truth_.worldToCell(start_.x + c * m.x - s * m.y, start_.y + s * m.x + c * m.y, &t)) continue;
    const double di = d[truth_.index(t)];
    aligned1 += di <= one;
    aligned2 += di <= two;
  }
  if (out.occupied_cells > 0) {
    out.within_1_cell = static_cast<double>(aligned1) / out.occupied_cells;
    out.within_2_cells = static_cast<double>(aligned2) / out.occupied_cells;
  }
  return out;
}

}  // namespace partial_map
