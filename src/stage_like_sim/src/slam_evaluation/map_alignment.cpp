#include "stage_like_sim/slam_evaluation/map_alignment.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "stage_like_sim/world/distance_transform.h"

namespace stage_like_sim {
namespace slam_evaluation {

MapAlignment measureMapAlignment(const slam::OccupancyGridData& map, const GridMap& truth, const Pose2D& start,
                                 const Pose2D& fit) {
  const Pose2D map_to_world = compose(start, fit);
  MapAlignment a;
  const std::vector<float> d2 = squaredDistanceTransform(truth.cells(), truth.width(), truth.height());
  // In truth cells: the distance transform counts cells of the truth grid, the rule map cells.
  const double one = map.resolution / truth.resolution() + 1e-6, two = 2.0 * one;
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      if (map.data[static_cast<std::size_t>(y) * map.width + x] < 100) continue;
      ++a.occupied;
      const Point2D w = transformPoint(
          map_to_world, {map.origin_x + (x + 0.5) * map.resolution, map.origin_y + (y + 0.5) * map.resolution});
      const int tx = truth.cellX(w.x), ty = truth.cellY(w.y);
      if (!truth.inside(tx, ty)) {
        ++a.outside;
        continue;
      }
      const double d = std::sqrt(d2[truth.index(tx, ty)]);
      a.within1 += d <= one;
      a.within2 += d <= two;
    }
  return a;
}

std::string mapAlignmentJson(const MapAlignment& a) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "{\"occupied_cells\": %zu, \"within_1_cell\": %.6g, \"within_2_cells\": %.6g}",
                a.occupied, a.occupied ? static_cast<double>(a.within1) / a.occupied : 0.0,
                a.occupied ? static_cast<double>(a.within2) / a.occupied : 0.0);
  return buf;
}

}  // namespace slam_evaluation
}  // namespace stage_like_sim
