#include "partial_map/repeated_goal_detector.h"

namespace partial_map {

bool RepeatedGoalDetector::reached(const Point2& p) {
  if (max_reached_ <= 0) return false;
  int count = 1;
  const double r2 = radius_ * radius_;
  for (const Point2& q : reached_) {
    const double dx = p.x - q.x, dy = p.y - q.y;
    if (dx * dx + dy * dy <= r2) ++count;
  }
  reached_.push_back(p);
  return count >= max_reached_;
}

}  // namespace partial_map
