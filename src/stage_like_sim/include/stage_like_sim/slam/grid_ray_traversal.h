// Exact grid traversal of a segment (Amanatides & Woo, "A Fast Voxel Traversal
// Algorithm for Ray Tracing", 1987): visits every cell the segment passes
// through, in order, from the start cell to the end cell, each once. Unlike
// Bresenham, no cell the beam crosses is skipped, so free space is cleared
// without holes and no cell the beam never touched is marked.
#pragma once

#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "stage_like_sim/slam/log_odds_grid.h"

namespace stage_like_sim {
namespace slam {

// Calls visit(CellIndex) for each cell on the segment (x0, y0) -> (x1, y1) [m],
// cells of size `resolution` as in LogOddsGrid::cellOf. Returns the number of cells.
template <typename Visitor>
int traverseSegment(double x0, double y0, double x1, double y1, double resolution, Visitor&& visit) {
  const double gx0 = x0 / resolution, gy0 = y0 / resolution;
  const double gx1 = x1 / resolution, gy1 = y1 / resolution;
  CellIndex c{static_cast<int>(std::floor(gx0)), static_cast<int>(std::floor(gy0))};
  const CellIndex end{static_cast<int>(std::floor(gx1)), static_cast<int>(std::floor(gy1))};
  const double dx = gx1 - gx0, dy = gy1 - gy0;
  const int step_x = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
  const int step_y = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Parametric distance t in [0, 1] to the next vertical / horizontal cell boundary.
  double t_max_x = step_x > 0 ? (c.x + 1 - gx0) / dx : (step_x < 0 ? (c.x - gx0) / dx : kInf);
  double t_max_y = step_y > 0 ? (c.y + 1 - gy0) / dy : (step_y < 0 ? (c.y - gy0) / dy : kInf);
  const double t_delta_x = step_x != 0 ? 1.0 / std::abs(dx) : kInf;
  const double t_delta_y = step_y != 0 ? 1.0 / std::abs(dy) : kInf;

  // A segment crosses exactly |dx cells| + |dy cells| boundaries; counting them
  // (instead of testing t <= 1) makes the walk end on the end cell even when
  // rounding puts t_max on the wrong side of a boundary.
  const int steps = std::abs(end.x - c.x) + std::abs(end.y - c.y);
  visit(c);
  for (int i = 0; i < steps; ++i) {
    const bool x_done = c.x == end.x, y_done = c.y == end.y;
    if (!x_done && (y_done || t_max_x < t_max_y)) {
      c.x += step_x;
      t_max_x += t_delta_x;
    } else {
      c.y += step_y;
      t_max_y += t_delta_y;
    }
    visit(c);
  }
  return steps + 1;
}

// The cells of traverseSegment as a vector (tests, debugging).
std::vector<CellIndex> cellsOnSegment(double x0, double y0, double x1, double y1, double resolution);

}  // namespace slam
}  // namespace stage_like_sim
