// Next-Best-View information gain (thesis §2.3.1, [13]; doc/thesis_choices.md item 4): the unknown area visible
// within laser range from n positions sampled around a candidate, by ray casting on the current map.
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "partial_map/grid_map.h"

namespace partial_map {

struct VisibleAreaParams {
  double range = 10.0;        // laser range [m]
  int num_rays = 0;           // rays per position; 0 = enough to hit every cell at full range
  int num_samples = 5;        // n: the candidate itself plus n-1 positions on a circle around it
  double sample_radius = 0.5; // radius of that circle [m]
  int num_threads = 1;        // candidates scored in parallel (the gains do not depend on it)
};

// The candidate, then n-1 positions evenly spaced on the circle, keeping only free cells.
std::vector<Cell> sampleViewPositions(const GridMap& grid, const Cell& candidate, const VisibleAreaParams& p);

class VisibleAreaGain {
 public:
  explicit VisibleAreaGain(const VisibleAreaParams& params) : params_(params) {}
  // Area [m^2] of the distinct unknown cells hit by the rays cast from every sampled position.
  // Rays stop at occupied cells and pass through unknown ones (optimistic, as in [13]).
  // With `enough` finite the casting stops as soon as the area reaches it, and the area counted so
  // far (>= enough) is returned: a test "area < enough" gets the same answer as with the full
  // count, and any area below `enough` is the exact one (the frontier rules, frontier_rules.h).
  double operator()(const GridMap& grid, const Cell& candidate,
                    double enough = std::numeric_limits<double>::infinity());

  // The cells a ray visits from a cell centre depend only on its angle, the resolution and the
  // range, not on where it starts: each ray's cell offsets, in order, up to the range.
  struct RayTable {
    int rays = 0;
    double resolution = 0.0, range = 0.0;
    std::vector<std::int32_t> begin;  // ray k's offsets are [begin[k], begin[k + 1])
    std::vector<std::int16_t> dx, dy;
  };
  // The table of `rays` rays at angles 2 pi (k + 0.5) / rays (shared by every evaluation in the
  // process with the same parameters; built once).
  static std::shared_ptr<const RayTable> rayTable(int rays, double resolution, double range);

  // One ray by exact grid traversal (Amanatides & Woo) from the centre of `from` (the reference the
  // table is checked against, test_visible_area_gain): calls visit(x, y) for every cell entered within
  // the range, in order, until it returns false or the ray leaves the grid.
  template <typename Visit>
  static void traverse(double resolution, double range, const Cell& from, double angle, Visit&& visit);

 private:
  VisibleAreaParams params_;
  std::shared_ptr<const RayTable> table_;
  std::vector<unsigned> stamp_;  // per-cell mark of the current evaluation (avoids clearing the grid)
  unsigned generation_ = 0;
};

template <typename Visit>
void VisibleAreaGain::traverse(double res, double range, const Cell& from, double angle, Visit&& visit) {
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
    if (t > range || !visit(x, y)) return;
  }
}

}  // namespace partial_map
