#include "partial_map/goal_blacklist.h"

namespace partial_map {

bool GoalBlacklist::contains(const Point2& p) const {
  const double r2 = radius_ * radius_;
  for (const Point2& q : points_) {
    const double dx = p.x - q.x, dy = p.y - q.y;
    if (dx * dx + dy * dy <= r2) return true;
  }
  return false;
}

}  // namespace partial_map
