// Exact grid traversal (Amanatides & Woo, "A Fast Voxel Traversal Algorithm for Ray Tracing", 1987):
// visits, in order, every cell a segment or ray passes through. Unlike Bresenham, no cell the line
// crosses is skipped, so a laser beam finds the first wall it really meets, a rasterized polygon edge
// has no gaps, and grid_slam clears free space without holes and marks no cell the beam never touched.
// One stepping rule (GridWalk) serves the simulator's rays (world/ray_casting.h) and grid_slam's beams
// (traverseSegment below).
#pragma once

#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "stage_like_sim/geometry/cell_index.h"

namespace stage_like_sim {

// The state of a walk in cell units: the current cell, and the line parameter at which the line
// meets the next vertical (t_max_x) and horizontal (t_max_y) cell boundary.
struct GridWalk {
  // Start (gx, gy) and direction (dx, dy), both in cells (world coordinates relative to the grid
  // origin, divided by the resolution); the line is (gx, gy) + t (dx, dy).
  GridWalk(double gx, double gy, double dx, double dy)
      : cell{static_cast<int>(std::floor(gx)), static_cast<int>(std::floor(gy))},
        step_x(dx > 0 ? 1 : -1),
        step_y(dy > 0 ? 1 : -1),
        t_max_x(dx != 0 ? ((cell.x + (dx > 0 ? 1 : 0)) - gx) / dx : kInf),
        t_max_y(dy != 0 ? ((cell.y + (dy > 0 ? 1 : 0)) - gy) / dy : kInf),
        t_delta_x(dx != 0 ? std::fabs(1.0 / dx) : kInf),
        t_delta_y(dy != 0 ? std::fabs(1.0 / dy) : kInf) {}

  // The next boundary crossed is a vertical one (on a tie, the horizontal one is taken first).
  bool nextStepIsX() const { return t_max_x < t_max_y; }
  // Moves to the neighbouring cell across the next vertical / horizontal boundary; returns the
  // parameter at which that cell is entered.
  double stepX() {
    const double t = t_max_x;
    t_max_x += t_delta_x;
    cell.x += step_x;
    return t;
  }
  double stepY() {
    const double t = t_max_y;
    t_max_y += t_delta_y;
    cell.y += step_y;
    return t;
  }

  static constexpr double kInf = std::numeric_limits<double>::infinity();
  CellIndex cell;
  int step_x, step_y;
  double t_max_x, t_max_y;
  double t_delta_x, t_delta_y;
};

// Calls visit(CellIndex) for each cell on the segment (x0, y0) -> (x1, y1) [m], from the start
// cell to the end cell, each once; cells of size `resolution` with cell (0, 0) at the origin (as
// slam::LogOddsGrid::cellOf). Returns the number of cells.
template <typename Visitor>
int traverseSegment(double x0, double y0, double x1, double y1, double resolution, Visitor&& visit) {
  const double gx0 = x0 / resolution, gy0 = y0 / resolution;
  const double gx1 = x1 / resolution, gy1 = y1 / resolution;
  GridWalk walk(gx0, gy0, gx1 - gx0, gy1 - gy0);
  const CellIndex end{static_cast<int>(std::floor(gx1)), static_cast<int>(std::floor(gy1))};

  // A segment crosses exactly |dx cells| + |dy cells| boundaries; counting them
  // (instead of testing t <= 1) makes the walk end on the end cell even when
  // rounding puts t_max on the wrong side of a boundary.
  const int steps = std::abs(end.x - walk.cell.x) + std::abs(end.y - walk.cell.y);
  visit(walk.cell);
  for (int i = 0; i < steps; ++i) {
    const bool x_done = walk.cell.x == end.x, y_done = walk.cell.y == end.y;
    if (!x_done && (y_done || walk.nextStepIsX())) {
      walk.stepX();
    } else {
      walk.stepY();
    }
    visit(walk.cell);
  }
  return steps + 1;
}

// The cells of traverseSegment as a vector (tests, debugging).
std::vector<CellIndex> cellsOnSegment(double x0, double y0, double x1, double y1, double resolution);

}  // namespace stage_like_sim
