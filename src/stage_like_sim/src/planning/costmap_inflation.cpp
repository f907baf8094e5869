#include "stage_like_sim/planning/costmap_inflation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stage_like_sim {
namespace planning {

namespace {
// Distance from the centre of a cell offset by (dx, dy) cells to the square of cell (0, 0).
double offsetToSquareDistance(int dx, int dy, double resolution) {
  const double ex = std::max(std::abs(dx) - 0.5, 0.0);
  const double ey = std::max(std::abs(dy) - 0.5, 0.0);
  return std::hypot(ex, ey) * resolution;
}
}  // namespace

uint8_t inflatedCost(double d, const InflationParams& params) {
  if (d <= params.robot_radius) return kInscribed;
  if (d >= params.inflation_radius) return kFreeSpace;
  // costmap_2d's exp(-k (d - r)) shape, shifted and rescaled so it reaches exactly zero at the
  // inflation radius instead of dropping there from a residual value: no cost step for A* to hug.
  const double k = params.cost_scaling_factor;
  const double tail = std::exp(-k * (params.inflation_radius - params.robot_radius));
  const double f = (std::exp(-k * (d - params.robot_radius)) - tail) / (1.0 - tail);
  return static_cast<uint8_t>(std::clamp(std::ceil(kMaxInflatedCost * f), 1.0, double(kMaxInflatedCost)));
}

Costmap inflateOccupancyGrid(const OccupancyGrid& grid, const InflationParams& params) {
  const GridGeometry& g = grid.geometry;
  if (g.width <= 0 || g.height <= 0) throw std::invalid_argument("occupancy grid is empty (0 cells)");
  if (!(g.resolution > 0.0) || !std::isfinite(g.resolution))
    throw std::invalid_argument("occupancy grid resolution must be positive, got " + std::to_string(g.resolution));
  if (grid.data.size() != g.size())
    throw std::invalid_argument("occupancy grid has " + std::to_string(grid.data.size()) + " values for " +
                                std::to_string(g.width) + " x " + std::to_string(g.height) + " cells");
  if (!(params.robot_radius >= 0.0) || params.inflation_radius < params.robot_radius)
    throw std::invalid_argument("inflation radius must be >= robot radius >= 0");

  Costmap cm;
  cm.geometry = g;
  cm.cost.assign(g.size(), kFreeSpace);
  cm.occupied.assign(g.size(), 0);
  cm.unknown.assign(g.size(), 0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const int v = grid.data[i];
    if (v < 0) {
      cm.unknown[i] = 1;
    } else if (v >= params.occupied_threshold) {
      cm.occupied[i] = 1;
      cm.cost[i] = kLethal;
    }
  }

  // Kernel of (offset, cost) pairs for every cell closer than the inflation radius to an obstacle
  // square. Costs grow as the distance shrinks, so the max over obstacles is the cost of the nearest.
  struct Tap { int dx, dy; uint8_t cost; };
  std::vector<Tap> kernel;
  const int reach = static_cast<int>(std::ceil(params.inflation_radius / g.resolution)) + 1;
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      if (dx == 0 && dy == 0) continue;
      const uint8_t c = inflatedCost(offsetToSquareDistance(dx, dy, g.resolution), params);
      if (c > kFreeSpace) kernel.push_back({dx, dy, c});
    }

  // Only obstacle cells on the boundary of an obstacle region can be nearest to a free cell
  // (stepping from an interior cell towards any free cell reaches a closer obstacle cell).
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      const int i = g.index(cx, cy);
      if (!cm.occupied[i]) continue;
      const bool boundary = cx == 0 || cy == 0 || cx == g.width - 1 || cy == g.height - 1 || !cm.occupied[i - 1] ||
                            !cm.occupied[i + 1] || !cm.occupied[i - g.width] || !cm.occupied[i + g.width];
      if (!boundary) continue;
      for (const Tap& t : kernel) {
        const int x = cx + t.dx, y = cy + t.dy;
        if (!g.inBounds(x, y)) continue;
        uint8_t& c = cm.cost[g.index(x, y)];
        if (c < t.cost) c = t.cost;  // lethal (254) > inscribed (253) > inflated, so obstacles stay lethal
      }
    }
  return cm;
}

}  // namespace planning
}  // namespace stage_like_sim
