#include "stage_like_sim/planning/goal_validation.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace stage_like_sim {
namespace planning {

GoalValidation validateGoal(const Costmap& cm, const Point2D& goal, double tolerance) {
  GoalValidation v;
  const GridGeometry& g = cm.geometry;
  int gx, gy;
  g.worldToCell(goal.x, goal.y, gx, gy);
  if (!g.inBounds(gx, gy)) {
    v.reason = "goal lies outside the costmap";
    return v;
  }
  if (cm.isTraversable(gx, gy)) {
    v.status = GoalCheck::kTraversable;
    v.cell_x = gx;
    v.cell_y = gy;
    return v;
  }
  const int reach = static_cast<int>(std::ceil(tolerance / g.resolution));
  double best = std::numeric_limits<double>::infinity();
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      const int x = gx + dx, y = gy + dy;
      if (!g.inBounds(x, y) || !cm.isTraversable(x, y)) continue;
      const Point2D c = g.cellCenter(x, y);
      const double d = std::hypot(c.x - goal.x, c.y - goal.y);
      if (d <= tolerance && d < best) {
        best = d;
        v.cell_x = x;
        v.cell_y = y;
      }
    }
  if (std::isfinite(best)) {
    v.status = GoalCheck::kAdjusted;
    return v;
  }
  char buf[200];
  std::snprintf(buf, sizeof buf, "goal (%.2f, %.2f) is %s and no free cell lies within %.2f m of it", goal.x, goal.y,
                cm.isOccupied(gx, gy) ? "inside a known obstacle" : "closer to an obstacle than the robot radius",
                tolerance);
  v.reason = buf;
  return v;
}

int firstBlockedPathPoint(const Costmap& cm, const std::vector<Point2D>& path, std::size_t from,
                          const Point2D& robot, double ignore_radius) {
  for (std::size_t i = from; i < path.size(); ++i) {
    if (std::hypot(path[i].x - robot.x, path[i].y - robot.y) <= ignore_radius) continue;
    int cx, cy;
    cm.geometry.worldToCell(path[i].x, path[i].y, cx, cy);
    if (!cm.isTraversable(cx, cy)) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace planning
}  // namespace stage_like_sim
