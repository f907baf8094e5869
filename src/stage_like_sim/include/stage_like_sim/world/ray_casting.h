// Ray casting on the ground-truth grid by exact grid traversal (Amanatides & Woo,
// "A fast voxel traversal algorithm for ray tracing", 1987; the stepping rule is shared,
// geometry/grid_traversal.h): visits, in order, every cell a segment or ray passes through, with
// the ray parameter at which it enters each cell. Used by the laser (first occupied cell) and by
// the rasterizer (polygon edges).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "stage_like_sim/geometry/grid_traversal.h"
#include "stage_like_sim/world/grid_map.h"

namespace stage_like_sim {

// Calls visit(ix, iy, t_enter) for each cell crossed by the ray from (x, y) (world
// metres) in direction (dx, dy) (unit vector) up to length max_t metres, while the
// cell is inside the grid and visit returns true. Returns the entry parameter of
// the cell where visit returned false, or +inf when the ray ended or left the grid.
template <typename Visit>
inline double traverseGrid(const GridMap& g, double x, double y, double dx, double dy, double max_t,
                           Visit&& visit) {
  const double inv_res = 1.0 / g.resolution();
  const double gx = (x - g.origin().x) * inv_res, gy = (y - g.origin().y) * inv_res;
  const double inf = std::numeric_limits<double>::infinity();
  // Parameters are in cells along the ray until converted back with the resolution.
  GridWalk walk(gx, gy, dx, dy);
  const double t_end = max_t * inv_res;
  double t = 0.0;
  const int w = g.width(), h = g.height();
  while (t <= t_end) {
    const int ix = walk.cell.x, iy = walk.cell.y;
    if (ix < 0 || iy < 0 || ix >= w || iy >= h) return inf;
    if (!visit(ix, iy, t * g.resolution())) return t * g.resolution();
    t = walk.nextStepIsX() ? walk.stepX() : walk.stepY();
  }
  return inf;
}

// Distance from (x, y) along `angle` to the first occupied cell boundary, or
// +inf if none within max_range (or the ray leaves the grid). 0 when (x, y)
// is itself in an occupied cell.
inline double castRay(const GridMap& g, double x, double y, double angle, double max_range) {
  const uint8_t* cells = g.cells().data();
  const int w = g.width();
  const double d = traverseGrid(g, x, y, std::cos(angle), std::sin(angle), max_range,
                                [cells, w](int ix, int iy, double) { return cells[static_cast<size_t>(iy) * w + ix] == 0; });
  return d <= max_range ? d : std::numeric_limits<double>::infinity();
}

// castRay with a clearance field (metres from each cell centre to the nearest occupied cell
// centre, the outside of the grid counting as occupied: DiscCollisionChecker::clearance) that lets
// the walk skip the free stretches: from a cell whose clearance is C cells, every cell the ray
// enters within C - sqrt(2) cells of the current point has its centre nearer than C to this cell's
// centre, so it is inside the grid and free. The skip takes the same boundary crossings the walk
// would (each axis's crossings, in order, summed the same way), so the cell reached, its entry
// parameter and therefore the returned distance are bit for bit those of castRay (gtest
// test_ray_casting). nullptr = castRay.
inline double castRayWithClearance(const GridMap& g, double x, double y, double angle, double max_range,
                                   const float* clearance_m) {
  if (!clearance_m) return castRay(g, x, y, angle, max_range);
  const double inf = std::numeric_limits<double>::infinity();
  const double res = g.resolution(), inv_res = 1.0 / res;
  GridWalk walk((x - g.origin().x) * inv_res, (y - g.origin().y) * inv_res, std::cos(angle), std::sin(angle));
  const double t_end = max_range * inv_res;
  const uint8_t* cells = g.cells().data();
  const int w = g.width(), h = g.height();
  // A float clearance of up to a few thousand cells is exact to well below this margin.
  constexpr double kMargin = M_SQRT2 + 0.01, kMinSkip = 3.0;
  double t = 0.0;
  while (t <= t_end) {
    const int ix = walk.cell.x, iy = walk.cell.y;
    if (ix < 0 || iy < 0 || ix >= w || iy >= h) return inf;
    const size_t i = static_cast<size_t>(iy) * w + ix;
    if (cells[i] != 0) {
      const double d = t * res;
      return d <= max_range ? d : inf;
    }
    const double skip = clearance_m[i] * inv_res - kMargin;
    if (skip >= kMinSkip) {
      // Every crossing below t + skip, in the walk's order: the cell entered last is where the walk
      // would stand, entered at the largest of them.
      const double until = t + skip;
      double last = t;
      while (walk.t_max_x < until) {
        last = walk.t_max_x;
        walk.t_max_x += walk.t_delta_x;
        walk.cell.x += walk.step_x;
      }
      while (walk.t_max_y < until) {
        last = std::max(last, walk.t_max_y);
        walk.t_max_y += walk.t_delta_y;
        walk.cell.y += walk.step_y;
      }
      t = std::max(t, last);
      continue;
    }
    t = walk.nextStepIsX() ? walk.stepX() : walk.stepY();
  }
  return inf;
}

}  // namespace stage_like_sim
