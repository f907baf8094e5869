// The goal state machine of the move_base stand-in, free of ROS: it plans, replans as the map grows
// or the path gets blocked, runs the local controller, and decides SUCCEEDED / ABORTED (with a
// reason). The planner node only feeds it maps, poses and time and forwards its outputs.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "stage_like_sim/planning/astar_planner.h"
#include "stage_like_sim/planning/costmap.h"
#include "stage_like_sim/planning/path_follower.h"
#include "stage_like_sim/planning/progress_monitor.h"
#include "stage_like_sim/planning/rotate_recovery.h"

namespace stage_like_sim {
namespace planning {

struct ExecutiveParams {
  double xy_goal_tolerance = 0.25;   // m, SUCCEEDED when the robot centre is this close to the goal
  double yaw_goal_tolerance = 0.2;   // rad, then turned to the goal heading (if the goal has one)
  double goal_tolerance = 0.2;       // m, navfn's default_tolerance: how far the plan may end from a blocked goal
  double planner_frequency = 1.0;    // Hz, max rate of replanning as the map grows (0 = only when blocked)
  double planner_patience = 3.0;     // s of failed planning before ABORTED "no path"
  int recovery_rotations = 1;        // full turns on the spot tried per goal before ABORTED "no progress" (0 = none)
  AStarParams astar;
  FollowerParams follower;
  ProgressParams progress;
};

enum class GoalState { kIdle, kActive, kSucceeded, kAborted };

struct ExecutiveOutput {
  VelocityCommand cmd;
  GoalState state = GoalState::kIdle;
  std::string reason;         // abort reason, or the reason of the latest replan (for logs)
  bool path_changed = false;  // a new global plan was made in this step
};

class NavigationExecutive {
 public:
  explicit NavigationExecutive(ExecutiveParams params = ExecutiveParams());

  // A new map: the goal is re-checked and the plan revalidated at the next step.
  void setCostmap(std::shared_ptr<const Costmap> costmap);
  std::shared_ptr<const Costmap> costmap() const { return costmap_; }

  // A new goal (replaces the current one). use_yaw = false ignores goal.yaw.
  void setGoal(const Pose2D& goal, bool use_yaw, double now);
  void cancel();

  ExecutiveOutput step(const Pose2D& robot, double now);

  GoalState state() const { return state_; }
  const std::vector<Point2D>& path() const { return follower_.path(); }
  const ExecutiveParams& params() const { return params_; }

  // One-shot plan for the make_plan service (does not touch the active goal). Empty if none;
  // `reason` says why.
  std::vector<Point2D> makePlan(const Point2D& start, const Point2D& goal, double tolerance, std::string& reason);

 private:
  // Plans from the robot to the goal; returns false with a reason if impossible right now.
  bool replan(const Pose2D& robot, std::string& reason);
  // A* between two world points on the (grown) costmap; the goal moved within `tolerance` if blocked.
  bool planBetween(const Point2D& start, const Point2D& goal, double tolerance, std::vector<Point2D>& path,
                   std::string& reason);
  ExecutiveOutput abort(const std::string& reason);
  // The costmap, grown so start and goal are inside it (unknown space around the map).
  std::shared_ptr<const Costmap> planningCostmap(const Point2D& start, const Point2D& goal);

  ExecutiveParams params_;
  AStarPlanner astar_;
  PathFollower follower_;
  ProgressMonitor progress_;
  RotateRecovery recovery_;
  int recoveries_used_ = 0;
  std::shared_ptr<const Costmap> costmap_;
  std::shared_ptr<const Costmap> grown_;  // cache of planningCostmap for the current costmap
  bool map_changed_ = false;          // since the last step: re-check the goal and the path
  bool map_newer_than_plan_ = false;  // since the last plan: periodic replanning is worth it

  GoalState state_ = GoalState::kIdle;
  Pose2D goal_;
  Point2D plan_goal_;  // where the plan ends: the goal, or the nearest free cell within goal_tolerance
  double goal_time_ = 0.0;
  bool use_yaw_ = false;
  bool have_plan_ = false;
  bool replan_requested_ = false;
  bool rotating_to_goal_ = false;
  bool progress_started_ = false;
  double last_plan_time_ = 0.0;
  double plan_failing_since_ = -1.0;
};

}  // namespace planning
}  // namespace stage_like_sim
