// Goals reached again and again without their frontier going away. A frontier whose unknown
// cells cannot be seen from where the robot can stand (unknown cells inside a thick wall, or
// behind a gap narrower than the robot) survives every visit; a goal kept back from walls and
// from the unknown (goal_clearance.h) is then reached and re-chosen forever, since only failed
// goals are blacklisted (doc/thesis_choices.md item 6). The navigator blacklists such a goal too.
#pragma once
#include <vector>

#include "partial_map/grid_map.h"

namespace partial_map {

class RepeatedGoalDetector {
 public:
  // max_reached <= 0 disables the detection.
  explicit RepeatedGoalDetector(double radius = 0.5, int max_reached = 2)
      : radius_(radius), max_reached_(max_reached) {}
  // Records a reached goal; true when goals within `radius` of it have now been reached
  // `max_reached` times (this one included).
  bool reached(const Point2& p);

 private:
  double radius_;
  int max_reached_;
  std::vector<Point2> reached_;
};

}  // namespace partial_map
