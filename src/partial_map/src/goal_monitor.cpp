#include "partial_map/goal_monitor.h"

#include <algorithm>
#include <cmath>

namespace partial_map {

double nearestFrontierCell(const GridMap& grid, const std::vector<Frontier>& frontiers, const Point2& goal) {
  double best = std::numeric_limits<double>::infinity();
  for (const Frontier& f : frontiers)
    for (const Cell& c : f.cells) {
      const Point2 p = grid.cellCenter(c);
      best = std::min(best, std::hypot(p.x - goal.x, p.y - goal.y));
    }
  return best;
}

double remainingAlongPath(const std::vector<Point2>& path, const Point2& robot) {
  if (path.empty()) return 0.0;
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < path.size(); ++k) {
    const double d = std::hypot(path[k].x - robot.x, path[k].y - robot.y);
    if (d < best) {
      best = d;
      nearest = k;
    }
  }
  double rest = best;
  for (std::size_t k = nearest + 1; k < path.size(); ++k)
    rest += std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y);
  return rest;
}

void GoalFrontierWatch::reset(double chosen_distance) {
  chosen_distance_ = chosen_distance;
  misses_ = 0;
  has_last_ = false;
}

double GoalFrontierWatch::radius() const {
  return chosen_distance_ >= 0.0 && slack_ >= 0.0 ? std::max(radius_, chosen_distance_ + slack_) : radius_;
}

bool GoalFrontierWatch::gone(unsigned long map_seq, double distance) {
  if (distance < radius()) {
    misses_ = 0;
  } else if (!has_last_ || map_seq != last_seq_ || misses_ == 0) {
    ++misses_;
  }
  has_last_ = true;
  last_seq_ = map_seq;
  return misses_ >= confirmations_;
}

void GoalProgressMonitor::start(double t, double remaining) {
  best_ = remaining;
  last_progress_t_ = t;
}

bool GoalProgressMonitor::stalled(double t, double remaining) {
  if (!enabled()) return false;
  if (remaining <= best_ - min_progress_) {
    best_ = remaining;
    last_progress_t_ = t;
  }
  return t - last_progress_t_ > timeout_;
}

}  // namespace partial_map
