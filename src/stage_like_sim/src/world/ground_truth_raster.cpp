#include "stage_like_sim/world/ground_truth_raster.h"

#include <algorithm>
#include <cmath>

namespace stage_like_sim {

GroundTruthRaster groundTruthRaster(const GridMap& g, const ReachableArea& ra, double want_res) {
  const int k =
      want_res > g.resolution() ? std::max(1, static_cast<int>(std::lround(want_res / g.resolution()))) : 1;
  GroundTruthRaster m;
  m.resolution = g.resolution() * k;
  m.width = (g.width() + k - 1) / k;
  m.height = (g.height() + k - 1) / k;
  m.origin = g.origin();
  m.data.assign(static_cast<size_t>(m.width) * m.height, -1);
  for (int cy = 0; cy < m.height; ++cy)
    for (int cx = 0; cx < m.width; ++cx) {
      int count[3] = {0, 0, 0};
      for (int y = cy * k; y < std::min(g.height(), (cy + 1) * k); ++y)
        for (int x = cx * k; x < std::min(g.width(), (cx + 1) * k); ++x) ++count[ra.cells[g.index(x, y)]];
      const int reach = count[ReachableArea::Reachable], obstacle = count[ReachableArea::Obstacle],
                unreachable = count[ReachableArea::Unreachable];
      std::int8_t v;
      if (reach >= obstacle && reach >= unreachable)
        v = 0;
      else if (obstacle >= unreachable)
        v = 100;
      else
        v = -1;
      m.data[static_cast<size_t>(cy) * m.width + cx] = v;
    }
  return m;
}

GridMap obstacleGrid(const GroundTruthRaster& r) {
  GridMap g(r.width, r.height, r.resolution, r.origin);
  for (std::size_t i = 0; i < r.data.size(); ++i) g.cells()[i] = r.data[i] == 100 ? 1 : 0;
  return g;
}

}  // namespace stage_like_sim
