// Reachable free space with the robot's footprint (see reachable_area.h).
#include "stage_like_sim/world/reachable_area.h"

#include <cmath>

#include "stage_like_sim/world/distance_transform.h"

namespace stage_like_sim {

ReachableArea computeReachableArea(const GridMap& g, double sx, double sy, double radius,
                                   const std::vector<float>* clearance_m) {
  const int w = g.width(), h = g.height();
  const double res = g.resolution();
  std::vector<float> own;
  if (!clearance_m) {
    // Seeds: obstacle cells and a one-cell frame outside the grid (the world edge).
    const int W = w + 2, H = h + 2;
    std::vector<uint8_t> obst(static_cast<size_t>(W) * H, 1);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) obst[static_cast<size_t>(y + 1) * W + x + 1] = g.occupied(x, y);
    const auto sq = squaredDistanceTransform(obst, W, H);
    own.resize(static_cast<size_t>(w) * h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        own[g.index(x, y)] = static_cast<float>(std::sqrt(sq[static_cast<size_t>(y + 1) * W + x + 1]) * res);
    clearance_m = &own;
  }
  const float clear_m = static_cast<float>(radius + 0.5 * res - 1e-6 * res);
  const std::vector<float>& clearance = *clearance_m;
  auto freeForRobot = [&](int x, int y) { return clearance[g.index(x, y)] >= clear_m; };

  ReachableArea out;
  out.cells.assign(static_cast<size_t>(w) * h, ReachableArea::Unreachable);
  std::vector<uint8_t> reach(static_cast<size_t>(w) * h, 0);
  const int x0 = g.cellX(sx), y0 = g.cellY(sy);
  if (g.inside(x0, y0) && !g.occupied(x0, y0)) {
    // The start cell seeds the fill even if the grid's C-space test is slightly more
    // conservative than the exact disc test the robot was placed with.
    std::vector<int> stack{y0 * w + x0};
    reach[stack.back()] = 1;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const int x = i % w, y = i / w;
      const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
      for (int k = 0; k < 4; ++k) {
        if (!g.inside(nx[k], ny[k])) continue;
        const int j = ny[k] * w + nx[k];
        if (!reach[j] && freeForRobot(nx[k], ny[k])) {
          reach[j] = 1;
          stack.push_back(j);
        }
      }
    }
  }
  const auto d_reach = squaredDistanceTransform(reach, w, h);
  const double r2 = (radius / res) * (radius / res) + 1e-9;
  for (size_t i = 0; i < out.cells.size(); ++i) {
    if (g.cells()[i]) {
      out.cells[i] = ReachableArea::Obstacle;
    } else if (d_reach[i] <= r2) {
      out.cells[i] = ReachableArea::Reachable;
      ++out.reachable_cells;
    }
  }
  out.area_m2 = out.reachable_cells * res * res;
  return out;
}

}  // namespace stage_like_sim
