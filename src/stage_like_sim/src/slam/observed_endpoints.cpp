// Endpoints that scan matching may use (see observed_endpoints.h).
#include "stage_like_sim/slam/observed_endpoints.h"

#include <cmath>

namespace stage_like_sim {
namespace slam {

namespace {
// True when the beam from `origin` to `end` (map frame) crosses a wall cell within `window` before
// its end and `end` lies behind that wall's surface by more than half a cell. The surface test
// tells a return from behind a mapped wall (the pose is off) from one further along the same wall
// at a grazing angle (a part not mapped yet), whose beam runs through the mapped wall's cells too.
bool behindAMappedWall(const LogOddsGrid& grid, const WallSurfels& surfels, const Point2D& origin,
                       const Point2D& end, double window, float occupied_log_odds) {
  const double res = grid.resolution();
  const double dx = end.x - origin.x, dy = end.y - origin.y, r = std::hypot(dx, dy);
  for (double d = 0.5 * res; d <= window && d < r; d += 0.5 * res) {
    const double k = 1.0 - d / r;
    const CellIndex c = grid.cellOf(origin.x + k * dx, origin.y + k * dy);
    if (!(grid.logOdds(c) > occupied_log_odds)) continue;
    Surfel wall;
    if (!surfels.surfel(c, &wall)) return true;  // too few returns for a surface: the cell is a wall
    return (end.x - wall.mean_x) * wall.normal_x + (end.y - wall.mean_y) * wall.normal_y < -0.5 * res;
  }
  return false;
}
}  // namespace

std::vector<ScanPoint> observedEndpoints(const LogOddsGrid& grid, const WallSurfels& surfels,
                                         const Pose2D& robot_pose, const Point2D& laser_origin,
                                         const std::vector<ScanPoint>& points, double behind_window,
                                         float occupied_log_odds, int min_points) {
  std::vector<ScanPoint> kept, hits;
  kept.reserve(points.size());
  hits.reserve(points.size());
  const Point2D origin = transformPoint(robot_pose, laser_origin);
  for (const ScanPoint& p : points) {
    if (!p.hit) continue;
    hits.push_back(p);
    const Point2D q = transformPoint(robot_pose, {p.x, p.y});
    if (grid.known(grid.cellOf(q.x, q.y)) ||
        behindAMappedWall(grid, surfels, origin, q, behind_window, occupied_log_odds))
      kept.push_back(p);
  }
  return static_cast<int>(kept.size()) >= min_points ? kept : hits;
}

}  // namespace slam
}  // namespace stage_like_sim
