#include "stage_like_sim/geometry/grid_traversal.h"

namespace stage_like_sim {

std::vector<CellIndex> cellsOnSegment(double x0, double y0, double x1, double y1, double resolution) {
  std::vector<CellIndex> cells;
  traverseSegment(x0, y0, x1, y1, resolution, [&cells](const CellIndex& c) { cells.push_back(c); });
  return cells;
}

}  // namespace stage_like_sim
