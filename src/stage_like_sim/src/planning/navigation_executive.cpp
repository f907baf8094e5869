#include "stage_like_sim/planning/navigation_executive.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "stage_like_sim/planning/goal_validation.h"

namespace stage_like_sim {
namespace planning {

namespace {
constexpr double kGrowMargin = 1.0;  // m of unknown space kept around start and goal when planning
std::string fmt(const char* f, double a, double b, double c = 0, double d = 0, double e = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d, e);
  return buf;
}
}  // namespace

NavigationExecutive::NavigationExecutive(ExecutiveParams params)
    : params_(params),
      astar_(params.astar),
      follower_(params.follower),
      progress_(params.progress),
      recovery_(0.5 * params.follower.max_vel_theta) {}

void NavigationExecutive::setCostmap(std::shared_ptr<const Costmap> costmap) {
  costmap_ = std::move(costmap);
  grown_.reset();
  map_changed_ = true;
  map_newer_than_plan_ = true;
}

void NavigationExecutive::setGoal(const Pose2D& goal, bool use_yaw, double now) {
  goal_ = goal;
  plan_goal_ = {goal.x, goal.y};
  use_yaw_ = use_yaw;
  goal_time_ = now;
  state_ = GoalState::kActive;
  have_plan_ = false;
  replan_requested_ = false;
  rotating_to_goal_ = false;
  plan_failing_since_ = -1.0;
  follower_.setPath({});
  progress_started_ = false;
  recovery_ = RotateRecovery(0.5 * params_.follower.max_vel_theta);
  recoveries_used_ = 0;
}

void NavigationExecutive::cancel() {
  state_ = GoalState::kIdle;
  have_plan_ = false;
  recovery_ = RotateRecovery(0.5 * params_.follower.max_vel_theta);
  follower_.setPath({});
}

ExecutiveOutput NavigationExecutive::abort(const std::string& reason) {
  state_ = GoalState::kAborted;
  have_plan_ = false;
  follower_.setPath({});
  ExecutiveOutput out;
  out.state = state_;
  out.reason = reason;
  return out;
}

std::shared_ptr<const Costmap> NavigationExecutive::planningCostmap(const Point2D& start, const Point2D& goal) {
  const double inside = 0.5 * kGrowMargin;
  if (costmap_->contains(start, inside) && costmap_->contains(goal, inside)) return costmap_;
  if (grown_ && grown_->contains(start, inside) && grown_->contains(goal, inside)) return grown_;
  grown_ = std::make_shared<const Costmap>(costmap_->grownToInclude({start, goal}, kGrowMargin));
  return grown_;
}

bool NavigationExecutive::planBetween(const Point2D& start, const Point2D& goal, double tolerance,
                                      std::vector<Point2D>& path, std::string& reason) {
  if (!costmap_ || costmap_->empty()) {
    reason = "no map received yet";
    return false;
  }
  const std::shared_ptr<const Costmap> cm = planningCostmap(start, goal);
  const GridGeometry& g = cm->geometry;
  const GoalValidation gv = validateGoal(*cm, goal, tolerance);
  if (gv.status == GoalCheck::kInObstacle) {
    reason = gv.reason;
    return false;
  }
  int sx, sy;
  g.worldToCell(start.x, start.y, sx, sy);
  if (cm->isOccupied(sx, sy)) {
    // The map was corrected under the robot: start from the nearest cell that is not an obstacle.
    const int reach = static_cast<int>(std::ceil(params_.astar.start_escape_radius / g.resolution));
    double best = std::numeric_limits<double>::infinity();
    int bx = sx, by = sy;
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        if (!g.inBounds(sx + dx, sy + dy) || cm->isOccupied(sx + dx, sy + dy)) continue;
        if (std::hypot(dx, dy) < best) {
          best = std::hypot(dx, dy);
          bx = sx + dx;
          by = sy + dy;
        }
      }
    if (!std::isfinite(best)) {
      reason = fmt("the robot at (%.2f, %.2f) is inside a known obstacle", start.x, start.y);
      return false;
    }
    sx = bx;
    sy = by;
  }
  const PlanResult res = astar_.plan(*cm, sx, sy, gv.cell_x, gv.cell_y);
  if (!res.found) {
    reason = fmt("no path from (%.2f, %.2f) to (%.2f, %.2f): the goal is not reachable through free or unknown "
                 "space (%.0f cells searched)",
                 start.x, start.y, goal.x, goal.y, double(res.expansions));
    return false;
  }
  path = res.points;
  // End exactly at the goal when its own cell is free (cell centres are up to half a cell off).
  if (gv.status == GoalCheck::kTraversable) path.back() = goal;
  return true;
}

bool NavigationExecutive::replan(const Pose2D& robot, std::string& reason) {
  std::vector<Point2D> path;
  if (!planBetween({robot.x, robot.y}, {goal_.x, goal_.y}, params_.goal_tolerance, path, reason)) return false;
  plan_goal_ = path.back();
  follower_.setPath(path);
  have_plan_ = true;
  return true;
}

std::vector<Point2D> NavigationExecutive::makePlan(const Point2D& start, const Point2D& goal, double tolerance,
                                                   std::string& reason) {
  std::vector<Point2D> path;
  if (!planBetween(start, goal, std::max(tolerance, 0.0), path, reason)) path.clear();
  return path;
}

ExecutiveOutput NavigationExecutive::step(const Pose2D& robot, double now) {
  ExecutiveOutput out;
  out.state = state_;
  if (state_ != GoalState::kActive) return out;
  if (!progress_started_) {
    progress_.reset(robot, now);
    progress_started_ = true;
  }
  if (!costmap_ || costmap_->empty()) {
    if (now - goal_time_ >= params_.planner_patience)
      return abort(fmt("no map received on /map within %.1f s of the goal", params_.planner_patience, 0));
    return out;
  }

  if (recovery_.active()) {
    out.cmd = recovery_.step(robot);
    if (recovery_.active()) {
      // A robot that cannot even turn (stalled) gives up after the usual timeout.
      if (now - recovery_.startedAt() >= std::max(params_.progress.timeout, 4.0 * M_PI / params_.follower.max_vel_theta))
        return abort(fmt("no progress: the robot moved less than %.2f m in %.1f s and could not turn on the spot",
                         params_.progress.distance, params_.progress.timeout));
      return out;
    }
    progress_.reset(robot, now);  // the turn is done: follow a fresh plan on the updated map
    replan_requested_ = true;
  }

  // The thesis's "frontier that becomes a wall": re-check the goal whenever the map changes.
  if (map_changed_ || !have_plan_) {
    const std::shared_ptr<const Costmap> cm = planningCostmap({robot.x, robot.y}, {goal_.x, goal_.y});
    const GoalValidation gv = validateGoal(*cm, {goal_.x, goal_.y}, params_.goal_tolerance);
    if (gv.status == GoalCheck::kInObstacle) return abort(gv.reason);
  }

  // Arrived: within the xy tolerance of where the plan ends, then turn to the goal heading.
  const double dist = std::hypot(plan_goal_.x - robot.x, plan_goal_.y - robot.y);
  if (dist <= params_.xy_goal_tolerance || rotating_to_goal_) {
    rotating_to_goal_ = true;
    const double err = normalizeAngle(goal_.yaw - robot.yaw);
    if (!use_yaw_ || std::abs(err) <= params_.yaw_goal_tolerance) {
      state_ = GoalState::kSucceeded;
      have_plan_ = false;
      out.state = state_;
      return out;
    }
    const double wmax = params_.follower.max_vel_theta;
    const double w = std::clamp(params_.follower.heading_gain * err, -wmax, wmax);
    out.cmd.w = std::copysign(std::max(std::abs(w), 0.3 * wmax), err);  // no crawling at the end
    if (!progress_.update(robot, now, /*count_turning=*/true))
      return abort(fmt("no progress: could not turn to the goal heading within %.1f s", params_.progress.timeout, 0));
    return out;
  }

  // Periodic replanning only has something to gain when the map changed since the last plan.
  bool need_plan = !have_plan_ || replan_requested_ ||
                   (map_newer_than_plan_ && params_.planner_frequency > 0.0 &&
                    now - last_plan_time_ >= 1.0 / params_.planner_frequency);
  std::string why = !have_plan_ ? "new goal" : replan_requested_ ? "local controller blocked" : "map updated";
  if (map_changed_ && have_plan_ &&
      firstBlockedPathPoint(*costmap_, follower_.path(), 0, {robot.x, robot.y}, params_.follower.robot_radius) >= 0) {
    need_plan = true;
    why = "path blocked by the updated map";
  }
  map_changed_ = false;
  if (need_plan) {
    std::string reason;
    last_plan_time_ = now;
    if (replan(robot, reason)) {
      map_newer_than_plan_ = false;
      plan_failing_since_ = -1.0;
      replan_requested_ = false;
      out.path_changed = true;
      out.reason = why;
    } else {
      replan_requested_ = true;  // retry at the next step
      if (plan_failing_since_ < 0.0) plan_failing_since_ = now;
      if (now - plan_failing_since_ >= params_.planner_patience) return abort(reason);
      if (!have_plan_) return out;  // wait (stopped) for a plan
    }
  }

  const FollowerOutput f = follower_.compute(robot, *costmap_);
  out.cmd = f.cmd;
  if (f.blocked) replan_requested_ = true;
  if (!progress_.update(robot, now)) {
    if (recoveries_used_ < params_.recovery_rotations) {
      ++recoveries_used_;
      recovery_.start(robot, now);
      out.cmd = recovery_.step(robot);
      out.reason = "no progress: rotate recovery";
      return out;
    }
    return abort(fmt("no progress: the robot moved less than %.2f m in %.1f s", params_.progress.distance,
                     params_.progress.timeout) +
                 (recoveries_used_ > 0 ? " (after a rotate recovery)" : ""));
  }
  return out;
}

}  // namespace planning
}  // namespace stage_like_sim
