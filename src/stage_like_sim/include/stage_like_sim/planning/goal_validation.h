// Goal-in-obstacle detection (the thesis's "frontier that becomes a wall", §6.1.2) and path
// validity checks against a new costmap.
#pragma once

#include <string>
#include <vector>

#include "stage_like_sim/planning/costmap.h"

namespace stage_like_sim {
namespace planning {

enum class GoalCheck {
  kTraversable,  // the goal cell itself is fine
  kAdjusted,     // the goal cell is not, but a traversable cell lies within the tolerance
  kInObstacle,   // known obstacle or too close to one, nothing traversable within the tolerance
};

struct GoalValidation {
  GoalCheck status = GoalCheck::kInObstacle;
  int cell_x = 0, cell_y = 0;  // the cell to plan to (valid unless kInObstacle)
  std::string reason;          // why the goal is rejected (kInObstacle only)
};

// Like navfn's default_tolerance: a goal whose cell is not traversable is moved to the nearest
// traversable cell within `tolerance` metres of it. The costmap must contain the goal.
GoalValidation validateGoal(const Costmap& costmap, const Point2D& goal, double tolerance);

// Index of the first path point whose cell is no longer traversable (occupied or inscribed) at or
// after `from`, or -1. Points within `ignore_radius` of `robot` are skipped: the robot's own cell may
// be inscribed after a map correction without the path being blocked.
int firstBlockedPathPoint(const Costmap& costmap, const std::vector<Point2D>& path, std::size_t from,
                          const Point2D& robot, double ignore_radius);

}  // namespace planning
}  // namespace stage_like_sim
