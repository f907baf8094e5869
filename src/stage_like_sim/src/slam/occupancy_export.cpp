#include "stage_like_sim/slam/occupancy_export.h"

#include <cmath>

namespace stage_like_sim {
namespace slam {

OccupancyGridData exportOccupancy(const LogOddsGrid& grid, const ExportParams& params) {
  OccupancyGridData out;
  out.resolution = grid.resolution();
  if (!grid.hasKnownCells()) return out;
  const CellIndex lo = grid.knownMin(), hi = grid.knownMax();
  out.width = hi.x - lo.x + 1;
  out.height = hi.y - lo.y + 1;
  out.origin_x = lo.x * grid.resolution();
  out.origin_y = lo.y * grid.resolution();
  out.data.assign(static_cast<std::size_t>(out.width) * out.height, -1);
  const float occupied = logOddsFromProbability(params.occupied_threshold);
  std::size_t i = 0;
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x, ++i) {
      const CellIndex c{x, y};
      if (!grid.known(c)) continue;
      const float l = grid.logOdds(c);
      if (params.probabilities)
        out.data[i] = static_cast<std::int8_t>(std::lround(100.0 * probabilityFromLogOdds(l)));
      else
        out.data[i] = l >= occupied ? 100 : 0;
    }
  }
  return out;
}

}  // namespace slam
}  // namespace stage_like_sim
