#include "stage_like_sim/slam/beam_update.h"

#include <algorithm>

#include "stage_like_sim/geometry/grid_traversal.h"

namespace stage_like_sim {
namespace slam {

int BeamUpdater::integrate(LogOddsGrid& grid, const Pose2D& laser_pose, const std::vector<ScanPoint>& points,
                           WallSurfels* surfels) {
  if (points.empty()) return 0;
  const double res = grid.resolution();
  std::vector<double> ex(points.size()), ey(points.size());
  CellIndex lo = grid.cellOf(laser_pose.x, laser_pose.y), hi = lo;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point2D e = transformPoint(laser_pose, {points[i].x, points[i].y});
    ex[i] = e.x;
    ey[i] = e.y;
    const CellIndex c = grid.cellOf(ex[i], ey[i]);
    lo.x = std::min(lo.x, c.x);
    lo.y = std::min(lo.y, c.y);
    hi.x = std::max(hi.x, c.x);
    hi.y = std::max(hi.y, c.y);
  }
  grid.reserve(lo, hi);  // one growth per scan at most

  const int w = hi.x - lo.x + 1, h = hi.y - lo.y + 1;
  marks_.assign(static_cast<std::size_t>(w) * h, 0);
  auto mark = [&](const CellIndex& c) -> unsigned char& {
    return marks_[static_cast<std::size_t>(c.y - lo.y) * w + (c.x - lo.x)];
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    const CellIndex end = grid.cellOf(ex[i], ey[i]);
    const bool hit = points[i].hit;
    if (hit && surfels) surfels->addHit(ex[i], ey[i], laser_pose.x, laser_pose.y);
    traverseSegment(laser_pose.x, laser_pose.y, ex[i], ey[i], res, [&](const CellIndex& c) {
      unsigned char& m = mark(c);
      if (hit && c == end) m = 2;
      else if (m == 0) m = 1;
    });
  }

  int updated = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const unsigned char m = marks_[static_cast<std::size_t>(y) * w + x];
      if (m == 0) continue;
      grid.update(CellIndex{lo.x + x, lo.y + y}, m == 2 ? model_.log_odds_hit : model_.log_odds_miss);
      ++updated;
    }
  }
  return updated;
}

}  // namespace slam
}  // namespace stage_like_sim
