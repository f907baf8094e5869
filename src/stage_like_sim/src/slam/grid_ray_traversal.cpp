#include "stage_like_sim/slam/grid_ray_traversal.h"

namespace stage_like_sim {
namespace slam {

std::vector<CellIndex> cellsOnSegment(double x0, double y0, double x1, double y1, double resolution) {
  std::vector<CellIndex> cells;
  traverseSegment(x0, y0, x1, y1, resolution, [&cells](const CellIndex& c) { cells.push_back(c); });
  return cells;
}

}  // namespace slam
}  // namespace stage_like_sim
