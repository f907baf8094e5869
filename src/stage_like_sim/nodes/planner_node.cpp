// move_base stand-in (thesis §5.2.1): a thin ROS adapter around planning::NavigationExecutive.
// /map -> costmap (inflation), tf map->base_link -> robot pose, move_base action goals -> executive,
// executive outputs -> /cmd_vel, /move_base/plan and the action result (with the abort reason).
// With ~lockstep (sync:=true, doc/interfaces.md) the control cycle runs on the simulator's steps instead of a
// timer (README "Lockstep"): the newest /map grid_slam announced for the step, the pose at the step's
// stamp, one command per cycle, counted in the answer so the simulator waits for it.
#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/Twist.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "lockstep_consumer.h"
#include "ros_conversions.h"
#include "stage_like_sim/lockstep/lockstep_barrier.h"

#include "stage_like_sim/planning/costmap_inflation.h"
#include "stage_like_sim/planning/navigation_executive.h"

namespace sp = stage_like_sim::planning;

namespace {

class PlannerNode {
 public:
  PlannerNode() : pnh_("~"), tf_listener_(tf_buffer_), server_(nh_, "move_base", false) {
    pnh_.param<std::string>("global_frame", global_frame_, "map");
    pnh_.param<std::string>("robot_base_frame", base_frame_, "base_link");
    pnh_.param("controller_frequency", controller_frequency_, 10.0);
    pnh_.param("transform_patience", transform_patience_, 5.0);
    pnh_.param("publish_costmap", publish_costmap_, true);

    pnh_.param("robot_radius", inflation_.robot_radius, inflation_.robot_radius);
    pnh_.param("inflation_radius", inflation_.inflation_radius, inflation_.inflation_radius);
    pnh_.param("cost_scaling_factor", inflation_.cost_scaling_factor, inflation_.cost_scaling_factor);
    pnh_.param("occupied_threshold", inflation_.occupied_threshold, inflation_.occupied_threshold);

    sp::ExecutiveParams p;
    pnh_.param("xy_goal_tolerance", p.xy_goal_tolerance, p.xy_goal_tolerance);
    pnh_.param("yaw_goal_tolerance", p.yaw_goal_tolerance, p.yaw_goal_tolerance);
    pnh_.param("goal_tolerance", p.goal_tolerance, p.goal_tolerance);
    pnh_.param("planner_frequency", p.planner_frequency, p.planner_frequency);
    pnh_.param("planner_patience", p.planner_patience, p.planner_patience);
    pnh_.param("recovery_rotations", p.recovery_rotations, p.recovery_rotations);
    pnh_.param("cost_factor", p.astar.cost_factor, p.astar.cost_factor);
    pnh_.param("neutral_cost", p.astar.neutral_cost, p.astar.neutral_cost);
    pnh_.param("unknown_cost", p.astar.unknown_cost, p.astar.unknown_cost);
    pnh_.param("start_escape_radius", p.astar.start_escape_radius, p.astar.start_escape_radius);
    p.follower.robot_radius = inflation_.robot_radius;
    pnh_.param("max_vel_x", p.follower.max_vel_x, p.follower.max_vel_x);
    pnh_.param("min_vel_x", p.follower.min_vel_x, p.follower.min_vel_x);
    pnh_.param("max_vel_theta", p.follower.max_vel_theta, p.follower.max_vel_theta);
    pnh_.param("lookahead", p.follower.lookahead, p.follower.lookahead);
    pnh_.param("sim_time", p.follower.sim_time, p.follower.sim_time);
    pnh_.param("progress_timeout", p.progress.timeout, p.progress.timeout);
    pnh_.param("progress_distance", p.progress.distance, p.progress.distance);
    if (controller_frequency_ <= 0.0) {
      ROS_WARN("~controller_frequency must be positive, using 10 Hz");
      controller_frequency_ = 10.0;
    }
    if (p.astar.neutral_cost <= 0.0) {
      ROS_WARN("~neutral_cost must be positive, using 50");
      p.astar.neutral_cost = 50.0;
    }
    executive_ = std::make_unique<sp::NavigationExecutive>(p);

    cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    plan_pub_ = pnh_.advertise<nav_msgs::Path>("plan", 1, true);
    // Same name as move_base's global costmap, so rviz configurations carry over.
    // Converted and sent only while someone listens (rviz): a latched publication is serialised on
    // every map even without subscribers. A subscriber that connects later gets the newest one at once.
    if (publish_costmap_)
      costmap_pub_ = pnh_.advertise<nav_msgs::OccupancyGrid>(
          "global_costmap/costmap", 1, [this](const ros::SingleSubscriberPublisher& pub) { onCostmapSubscriber(pub); },
          ros::SubscriberStatusCallback(), ros::VoidConstPtr(), false);
    map_sub_ = nh_.subscribe("map", 1, &PlannerNode::onMap, this);
    // As move_base: a PoseStamped on /move_base_simple/goal (rviz's 2D Nav Goal) becomes an action goal.
    simple_goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &PlannerNode::onSimpleGoal, this);
    action_goal_pub_ = nh_.advertise<move_base_msgs::MoveBaseActionGoal>("move_base/goal", 1);
    make_plan_srv_ = pnh_.advertiseService("make_plan", &PlannerNode::onMakePlan, this);
    server_.registerGoalCallback([this] { onGoal(); });
    server_.registerPreemptCallback([this] { onPreempt(); });
    server_.start();
    pnh_.param("lockstep", lockstep_, false);
    pnh_.param("lockstep_input_timeout", lockstep_input_timeout_, 10.0);
    if (lockstep_) {
      control_schedule_.reset(new stage_like_sim::lockstep::PeriodicSchedule(1.0 / controller_frequency_));
      const std::string name = pnh_.param<std::string>("lockstep_name", ros::this_node::getName().substr(1));
      consumer_.reset(new lockstep_consumer::LockstepConsumer(
          nh_, name, [this](const explore_msgs::LockstepStep& s) { onStep(s); }));
      // /map from grid_slam in, /cmd_vel to the simulator out (it counts them).
      consumer_->joinWhenConnected(nh_, static_cast<unsigned>(pnh_.param("lockstep_tf_publishers", 2)), [this] {
        return map_sub_.getNumPublishers() >= 1 && cmd_pub_.getNumSubscribers() >= 1;
      }, 60.0);
      ROS_INFO("move_base stand-in: lockstep consumer '%s'", name.c_str());
    } else {
      timer_ = nh_.createTimer(ros::Duration(1.0 / controller_frequency_), &PlannerNode::onTimer, this);
    }
    ROS_INFO("move_base stand-in ready: robot radius %.2f m, inflation radius %.2f m, frames %s -> %s",
             inflation_.robot_radius, inflation_.inflation_radius, global_frame_.c_str(), base_frame_.c_str());
  }

 // Printed (not logged) because rosconsole is already shut down when ros::spin() returns.
  void printStatistics() const {
    std::printf("move_base: %ld control steps, %.3f ms mean, %.2f ms max; %ld maps, %.2f ms mean inflation\n",
                steps_, steps_ ? 1e3 * step_seconds_ / steps_ : 0.0, 1e3 * step_max_, maps_,
                maps_ ? 1e3 * map_seconds_ / maps_ : 0.0);
    std::fflush(stdout);
  }

 private:
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    if (lockstep_) {  // used at the step whose answers announce it (onStep), not on arrival
      std::lock_guard<std::mutex> lock(maps_mutex_);
      buffered_maps_[msg->header.stamp] = msg;
      while (buffered_maps_.size() > 4) buffered_maps_.erase(buffered_maps_.begin());
      return;
    }
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    applyMap(msg);
  }

  void applyMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    if (!msg->header.frame_id.empty() && msg->header.frame_id != global_frame_) {
      ROS_ERROR_THROTTLE(10.0, "ignoring /map in frame '%s': the planner works in '%s'", msg->header.frame_id.c_str(),
                         global_frame_.c_str());
      return;
    }
    const double yaw = ros_conversions::yawOf(msg->info.origin.orientation);
    if (std::abs(yaw) > 1e-6)
      ROS_WARN_THROTTLE(10.0, "/map origin is rotated by %.3f rad; the planner ignores the rotation", yaw);
    sp::OccupancyGrid grid;
    grid.geometry.width = static_cast<int>(msg->info.width);
    grid.geometry.height = static_cast<int>(msg->info.height);
    grid.geometry.resolution = msg->info.resolution;
    grid.geometry.origin_x = msg->info.origin.position.x;
    grid.geometry.origin_y = msg->info.origin.position.y;
    grid.data = msg->data;
    try {
      const ros::WallTime t0 = ros::WallTime::now();
      auto costmap = std::make_shared<const sp::Costmap>(sp::inflateOccupancyGrid(grid, inflation_));
      executive_->setCostmap(costmap);
      map_seconds_ += (ros::WallTime::now() - t0).toSec();
      ++maps_;
      if (publish_costmap_) {
        costmap_header_ = msg->header;
        costmap_info_ = msg->info;
        costmap_ = costmap;
        if (costmap_pub_.getNumSubscribers() > 0) costmap_pub_.publish(costmapMessage());
      }
    } catch (const std::exception& e) {
      ROS_ERROR("ignoring a bad /map (keeping the previous one): %s", e.what());
    }
  }

  nav_msgs::OccupancyGrid costmapMessage() const {  // mutex_ held
    nav_msgs::OccupancyGrid out;
    out.header = costmap_header_;
    out.info = costmap_info_;
    out.data = sp::costmapToOccupancyValues(*costmap_);
    return out;
  }

  void onCostmapSubscriber(const ros::SingleSubscriberPublisher& pub) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    if (costmap_) pub.publish(costmapMessage());
  }

  // The newest pose, or in lockstep the pose at `stamp` exactly (grid_slam's map -> odom and the
  // simulator's odom -> base_link of that step), waited for in wall time.
  bool robotPose(stage_like_sim::Pose2D& pose, const ros::Time& stamp = ros::Time(0)) {
    try {
      if (!stamp.isZero())
        lockstep_consumer::waitForTransform(tf_buffer_, global_frame_, base_frame_, stamp, lockstep_input_timeout_, nullptr);
      const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(global_frame_, base_frame_, stamp);
      pose = ros_conversions::pose2DOf(t.transform);
      last_tf_ok_ = ros::WallTime::now();
      return true;
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(5.0, "no robot pose (%s -> %s): %s", global_frame_.c_str(), base_frame_.c_str(), e.what());
      return false;
    }
  }

  // A pose in any frame tf knows, expressed in the global frame.
  bool toGlobal(const geometry_msgs::PoseStamped& in, stage_like_sim::Pose2D& out, bool& has_heading, std::string& error) {
    const auto& q = in.pose.orientation;
    const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    if (!std::isfinite(norm) || norm < 1e-6 || !std::isfinite(in.pose.position.x) || !std::isfinite(in.pose.position.y)) {
      error = "the pose has a non-finite position or an invalid (zero) quaternion";
      return false;
    }
    has_heading = true;
    geometry_msgs::PoseStamped p = in;
    p.pose.orientation.x /= norm;
    p.pose.orientation.y /= norm;
    p.pose.orientation.z /= norm;
    p.pose.orientation.w /= norm;
    const std::string frame = in.header.frame_id.empty() ? global_frame_ : in.header.frame_id;
    try {
      if (frame != global_frame_) {
        const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(global_frame_, frame, ros::Time(0));
        tf2::doTransform(p, p, t);
      }
    } catch (const tf2::TransformException& e) {
      error = "cannot transform the pose from '" + frame + "' to '" + global_frame_ + "': " + e.what();
      return false;
    }
    out = ros_conversions::pose2DOf(p.pose);
    return true;
  }

  void onGoal() {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    const move_base_msgs::MoveBaseGoal::ConstPtr goal = server_.acceptNewGoal();  // preempts an active goal
    ++goals_received_;
    stage_like_sim::Pose2D g;
    bool has_heading = false;
    std::string error;
    if (!toGlobal(goal->target_pose, g, has_heading, error)) {
      finish(sp::GoalState::kAborted, "rejected goal: " + error);
      return;
    }
    goal_accepted_ = ros::WallTime::now();
    ROS_INFO("new goal (%.2f, %.2f, %.2f rad) in %s", g.x, g.y, g.yaw, global_frame_.c_str());
    executive_->setGoal(g, has_heading, ros::Time::now().toSec());
  }

  void onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& goal) {
    move_base_msgs::MoveBaseActionGoal action_goal;
    action_goal.header.stamp = ros::Time::now();
    action_goal.goal.target_pose = *goal;
    action_goal_pub_.publish(action_goal);
  }

  void onPreempt() {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    if (server_.isNewGoalAvailable()) return;  // onGoal() follows and preempts the old goal
    executive_->cancel();
    stop();
    server_.setPreempted(move_base_msgs::MoveBaseResult(), "goal cancelled");
    ROS_INFO("goal cancelled");
  }

  void onTimer(const ros::TimerEvent&) { controlCycle(ros::Time::now()); }

  // One step of the simulator (README "Lockstep"): the map grid_slam announced for this step, a
  // pending stop, the control cycle when due, then the answer with the commands published so far
  // (the simulator waits for all of them) and the goals received / finished (the navigator reads them).
  void onStep(const explore_msgs::LockstepStep& step) {
    const ros::Time t = step.stamp;
    if (!lockstep_consumer::waitForClock(t, lockstep_input_timeout_))
      ROS_ERROR("move_base: /clock did not reach the step at %.3f s within %.0f s", t.toSec(), lockstep_input_timeout_);
    std::uint64_t map_ns = 0, v = 0;
    for (const auto& d : step.done)
      if (lockstep_consumer::announced(step, d.consumer, "map_stamp", &v)) map_ns = std::max(map_ns, v);
    if (map_ns != 0 && map_ns != applied_map_ns_) {
      ros::Time want;
      want.fromNSec(map_ns);
      nav_msgs::OccupancyGrid::ConstPtr map;
      lockstep_consumer::waitFor(
          [&] {
            std::lock_guard<std::mutex> lock(maps_mutex_);
            const auto it = buffered_maps_.find(want);
            if (it != buffered_maps_.end()) map = it->second;
            return map != nullptr;
          },
          lockstep_input_timeout_);
      if (map) {
        std::lock_guard<std::recursive_mutex> lock(mutex_);
        applyMap(map);
      } else {
        ROS_ERROR("move_base: the /map stamped %.3f s did not arrive within %.0f s", want.toSec(), lockstep_input_timeout_);
      }
      applied_map_ns_ = map_ns;
    }
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    in_step_ = true;
    if (stop_pending_) stop();
    if (control_schedule_->due(static_cast<stage_like_sim::lockstep::Stamp>(t.toNSec()))) controlCycle(t);
    in_step_ = false;
    // The next control cycle is the next step it needs (a goal sent meanwhile waits for it too).
    consumer_->done(t, {{"cmd_vel", cmd_count_},
                        {"goals_received", goals_received_},
                        {"goals_finished", goals_received_ - (server_.isActive() ? 1 : 0)},
                        {stage_like_sim::lockstep::LockstepBarrier::kNextKey,
                         static_cast<std::uint64_t>(control_schedule_->next())}});
  }

  void controlCycle(const ros::Time& now) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    if (!server_.isActive() || executive_->state() != sp::GoalState::kActive) return;
    stage_like_sim::Pose2D robot;
    if (!robotPose(robot, lockstep_ ? now : ros::Time(0))) {
      stop();
      // Wall time: with a fast simulator a few simulated seconds of tf lag are only milliseconds.
      if ((ros::WallTime::now() - std::max(last_tf_ok_, goal_accepted_)).toSec() > transform_patience_)
        finish(sp::GoalState::kAborted, "no robot pose: tf " + global_frame_ + " -> " + base_frame_ + " unavailable");
      return;
    }
    const ros::WallTime t0 = ros::WallTime::now();
    const sp::ExecutiveOutput out = executive_->step(robot, now.toSec());
    const double dt = (ros::WallTime::now() - t0).toSec();
    step_seconds_ += dt;
    step_max_ = std::max(step_max_, dt);
    ++steps_;
    if (out.path_changed) publishPath(executive_->path());
    if (out.state != sp::GoalState::kActive) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "goal reached at (%.2f, %.2f)", robot.x, robot.y);
      finish(out.state, out.state == sp::GoalState::kSucceeded ? std::string(buf) : out.reason);
      return;
    }
    geometry_msgs::Twist cmd;
    cmd.linear.x = out.cmd.v;
    cmd.angular.z = out.cmd.w;
    publishCmd(cmd);
    move_base_msgs::MoveBaseFeedback fb;
    fb.base_position.header.frame_id = global_frame_;
    fb.base_position.header.stamp = ros::Time::now();
    fb.base_position.pose.position.x = robot.x;
    fb.base_position.pose.position.y = robot.y;
    fb.base_position.pose.orientation = ros_conversions::quaternionOfYaw(robot.yaw);
    server_.publishFeedback(fb);
  }

  void finish(sp::GoalState state, const std::string& text) {
    stop();
    executive_->cancel();
    if (!server_.isActive()) return;
    if (state == sp::GoalState::kSucceeded) {
      ROS_INFO("%s", text.c_str());
      server_.setSucceeded(move_base_msgs::MoveBaseResult(), text);
    } else {
      ROS_WARN("goal aborted: %s", text.c_str());
      server_.setAborted(move_base_msgs::MoveBaseResult(), text);
    }
  }

  // In lockstep a command is sent only while handling a step, so the simulator (which counts them)
  // has every one before it moves on; a stop from a callback in between goes out with the next step.
  void stop() {
    if (lockstep_ && !in_step_) {
      stop_pending_ = true;
      return;
    }
    stop_pending_ = false;
    publishCmd(geometry_msgs::Twist());
  }

  void publishCmd(const geometry_msgs::Twist& cmd) {
    cmd_pub_.publish(cmd);
    ++cmd_count_;
  }

  nav_msgs::Path toPath(const std::vector<stage_like_sim::Point2D>& points, const double* final_yaw) const {
    nav_msgs::Path path;
    path.header.frame_id = global_frame_;
    path.header.stamp = ros::Time::now();
    for (std::size_t i = 0; i < points.size(); ++i) {
      geometry_msgs::PoseStamped ps;
      ps.header = path.header;
      ps.pose.position.x = points[i].x;
      ps.pose.position.y = points[i].y;
      double yaw = 0.0;
      if (i + 1 < points.size()) yaw = std::atan2(points[i + 1].y - points[i].y, points[i + 1].x - points[i].x);
      else if (final_yaw) yaw = *final_yaw;
      else if (i > 0) yaw = std::atan2(points[i].y - points[i - 1].y, points[i].x - points[i - 1].x);
      ps.pose.orientation = ros_conversions::quaternionOfYaw(yaw);
      path.poses.push_back(ps);
    }
    return path;
  }

  void publishPath(const std::vector<stage_like_sim::Point2D>& points) { plan_pub_.publish(toPath(points, nullptr)); }

  // nav_msgs/GetPlan as move_base offers it: an empty start frame means "from the robot".
  bool onMakePlan(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& resp) {
    resp.plan.header.frame_id = global_frame_;
    resp.plan.header.stamp = ros::Time::now();
    stage_like_sim::Pose2D start, goal;
    bool heading = false;
    std::string error;
    if (req.start.header.frame_id.empty()) {
      if (!robotPose(start)) {
        ROS_WARN("make_plan: no start given and no robot pose available");
        return true;
      }
    } else if (!toGlobal(req.start, start, heading, error)) {
      ROS_WARN("make_plan: bad start: %s", error.c_str());
      return true;
    }
    if (!toGlobal(req.goal, goal, heading, error)) {
      ROS_WARN("make_plan: bad goal: %s", error.c_str());
      return true;
    }
    std::string reason;
    const std::vector<stage_like_sim::Point2D> points =
        executive_->makePlan({start.x, start.y}, {goal.x, goal.y}, std::isfinite(req.tolerance) ? req.tolerance : 0.0,
                             reason);
    if (points.empty()) {
      ROS_WARN("make_plan: %s", reason.c_str());
      return true;
    }
    resp.plan = toPath(points, &goal.yaw);
    return true;
  }

  ros::NodeHandle nh_, pnh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction> server_;
  ros::Publisher cmd_pub_, plan_pub_, costmap_pub_;
  bool publish_costmap_ = true;
  std_msgs::Header costmap_header_;  // the newest costmap and its map's header, for a new subscriber
  nav_msgs::MapMetaData costmap_info_;
  std::shared_ptr<const sp::Costmap> costmap_;
  ros::Subscriber map_sub_, simple_goal_sub_;
  ros::Publisher action_goal_pub_;
  ros::ServiceServer make_plan_srv_;
  ros::Timer timer_;
  std::string global_frame_, base_frame_;
  double controller_frequency_ = 10.0, transform_patience_ = 5.0;
  ros::WallTime last_tf_ok_, goal_accepted_;
  sp::InflationParams inflation_;
  std::unique_ptr<sp::NavigationExecutive> executive_;
  // Goal callbacks, the control cycle and the step handler (its own thread in lockstep) share the executive.
  std::recursive_mutex mutex_;
  // Lockstep (README "Lockstep").
  bool lockstep_ = false, in_step_ = false, stop_pending_ = false;
  double lockstep_input_timeout_ = 10.0;
  std::uint64_t cmd_count_ = 0, goals_received_ = 0, applied_map_ns_ = 0;
  std::unique_ptr<stage_like_sim::lockstep::PeriodicSchedule> control_schedule_;
  std::mutex maps_mutex_;
  std::map<ros::Time, nav_msgs::OccupancyGrid::ConstPtr> buffered_maps_;
  std::unique_ptr<lockstep_consumer::LockstepConsumer> consumer_;  // last: its thread stops first
  long steps_ = 0, maps_ = 0;  // timing figures, logged at shutdown
  double step_seconds_ = 0.0, step_max_ = 0.0, map_seconds_ = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "move_base");
  PlannerNode node;
  ros::spin();
  node.printStatistics();
  return 0;
}
