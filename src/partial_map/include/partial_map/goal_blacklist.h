// Failed goals (doc/thesis_choices.md item 6): the frontier cells within a radius of a failed goal are not
// used again, so the frontier that produced the failure is not chosen again.
#pragma once
#include <vector>

#include "partial_map/grid_map.h"

namespace partial_map {

class GoalBlacklist {
 public:
  explicit GoalBlacklist(double radius = 0.5) : radius_(radius) {}
  void add(const Point2& p) { points_.push_back(p); }
  // True when `p` lies within the radius of a failed goal.
  bool contains(const Point2& p) const;
  std::size_t size() const { return points_.size(); }
  double radius() const { return radius_; }

 private:
  double radius_;
  std::vector<Point2> points_;
};

}  // namespace partial_map
