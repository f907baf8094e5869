// The navigator's two judgements about the goal it is driving to, ROS-free so they can be tested on
// hand-made grids: is the goal's frontier still there (with hysteresis), and is the robot still
// getting closer (explore_lite's progress_timeout). Neither is in the thesis, whose goals are kept
// until reached (§5.3) and whose failures are the planner's (doc/thesis_choices.md item 6).
#pragma once
#include <limits>
#include <vector>

#include "partial_map/frontier_detection.h"
#include "partial_map/grid_map.h"

namespace partial_map {

// Distance [m] from `goal` to the nearest cell centre of any of `frontiers`; infinity when none.
double nearestFrontierCell(const GridMap& grid, const std::vector<Frontier>& frontiers, const Point2& goal);

// Whether the current goal's frontier is gone. A frontier cell within `radius` of the goal counts
// as its frontier; the radius grows to the goal's own distance from its frontier when chosen (plus
// `slack`; negative = `radius` alone), since the goal is set back from walls and from the unknown
// (goal_clearance.h) and a goal placed 0.6 m from its frontier must not count as gone at the first
// look. It is gone after
// `confirmations` looks at distinct maps in a row that found no such cell: a frontier that
// flickers out of one map update and back into the next does not preempt the goal.
class GoalFrontierWatch {
 public:
  explicit GoalFrontierWatch(double radius = 0.5, int confirmations = 1, double slack = 0.1)
      : radius_(radius), confirmations_(confirmations < 1 ? 1 : confirmations), slack_(slack) {}
  // A new goal, `chosen_distance` from its frontier's nearest cell when chosen (negative: unknown).
  void reset(double chosen_distance = -1.0);
  double radius() const;
  // One look at the map with sequence number `map_seq`: `distance` from the goal to the nearest
  // frontier cell (infinity when there is none). True when the frontier counts as gone. Repeated
  // looks at the same map count once.
  bool gone(unsigned long map_seq, double distance);
  int misses() const { return misses_; }

 private:
  double radius_;
  int confirmations_;
  double slack_;
  double chosen_distance_ = -1.0;
  int misses_ = 0;
  bool has_last_ = false;
  unsigned long last_seq_ = 0;
};

// Distance still to drive along `path` (the planner's global plan, start to goal): from the robot to
// the nearest path point, then along the path to its end. It shrinks as the robot follows the plan
// even when the planner does not publish a new one (it replans only as the map changes). 0 for an
// empty path.
double remainingAlongPath(const std::vector<Point2>& path, const Point2& robot);

// explore_lite's progress_timeout: a goal has failed when the distance still to drive has not
// fallen `min_progress` below its best for `timeout` seconds. The distance is the planner's newest
// path length when there is one, otherwise the straight line (a detour makes the straight line
// grow, so a path-less monitor needs a longer timeout). Unlike a fixed goal timeout, a far goal
// the robot keeps driving towards never fails. timeout <= 0 disables it.
class GoalProgressMonitor {
 public:
  explicit GoalProgressMonitor(double timeout = 0.0, double min_progress = 0.5)
      : timeout_(timeout), min_progress_(min_progress) {}
  void start(double t, double remaining);
  // True once the robot has not progressed for the timeout.
  bool stalled(double t, double remaining);
  double sinceProgress(double t) const { return t - last_progress_t_; }
  bool enabled() const { return timeout_ > 0.0; }

 private:
  double timeout_, min_progress_;
  double best_ = std::numeric_limits<double>::infinity();
  double last_progress_t_ = 0.0;
};

}  // namespace partial_map
