// navigator node (thesis §5.3 "Navigator"): asks exploration/next_goal for goals while the robot
// drives (asynchronous requests), sends them to move_base, stores a goal that arrives early until
// the current one is finished, counts failures and blacklists them, ends on NO_FRONTIERS /
// EARLY_STOP / time limit, and records the measurements of SPEC §5 (library: exploration_metrics).
// With ~lockstep (sync:=true, SPEC §8) it is the last stage of the simulator's steps (stage_like_sim
// README "Lockstep"): everything it does happens at a step, after grid_slam and the planner have
// handled it, with the inputs they announced for it (lockstep_view.h), so a run is the same on any load.
#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <sys/stat.h>

#include <actionlib/client/simple_action_client.h>
#include <condition_variable>
#include <deque>
#include <thread>
#include <explore_msgs/ExplorationStatus.h>
#include <explore_msgs/LockstepDone.h>
#include <explore_msgs/LockstepStep.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_msgs/TFMessage.h>
#include <explore_msgs/GetGroundTruth.h>
#include <explore_msgs/GetNextGoal.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Path.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include "partial_map/decision_log.h"
#include "partial_map/exploration_metrics.h"
#include "partial_map/lockstep_view.h"
#include "partial_map/goal_monitor.h"
#include "partial_map/repeated_goal_detector.h"
#include "partial_map/strategies/strategy_factory.h"
#include "ros_conversions.h"

namespace partial_map {

using MoveBaseClient = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;

namespace {
double wallNow() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}
double dist(const geometry_msgs::Point& a, const geometry_msgs::Point& b) { return std::hypot(a.x - b.x, a.y - b.y); }
// A subscription only there to count a topic's publishers (it shares the node's connection).
template <class M>
void ignoreMessage(const boost::shared_ptr<const M>&) {}

// Polls `ready` for at most `seconds` of wall time (simulated time stands still in lockstep until
// the navigator answers, so ros::Duration waits would never end).
bool waitWall(const std::function<bool()>& ready, double seconds) {
  const double deadline = wallNow() + seconds;
  while (!ready()) {
    if (!ros::ok() || wallNow() > deadline) return ready();
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}
bool makeDirs(const std::string& path) {
  for (std::size_t pos = 1; pos != std::string::npos;) {
    pos = path.find('/', pos + 1);
    const std::string part = path.substr(0, pos);
    if (mkdir(part.c_str(), 0755) != 0 && errno != EEXIST) return false;
  }
  return true;
}
}  // namespace

struct GoalRequestResult {
  bool ok = false;
  unsigned long map_count = 0;  // the navigator's /map count when the request was made
  explore_msgs::GetNextGoal srv;
};

class NavigatorNode {
 public:
  NavigatorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : nh_(nh), tf_listener_(tf_buffer_), move_base_("move_base", true), step_filter_("navigator") {
    pnh.param<std::string>("strategy", summary_.strategy, "layout");
    pnh.param("alpha", summary_.alpha, 0.5);
    pnh.param<std::string>("world", summary_.world, "");
    int seed;
    pnh.param("seed", seed, 0);
    summary_.seed = seed;
    pnh.param("sync", sync_, false);
    pnh.param("time_limit", time_limit_, 0.0);
    pnh.param<std::string>("results_dir", results_dir_, "");
    pnh.param("sample_period", sample_period_, 1.0);
    pnh.param("replan_period", replan_period_, 5.0);
    // In sync mode the clock stands still while a goal is computed, so a goal computed ahead of
    // time gains no simulated time over one computed on arrival (from a fresher map); the
    // periodic request then only checks that the goal's frontier is still there.
    pnh.param("precompute_next_goal", precompute_next_goal_, !sync_);
    // 0 = none: ~progress_timeout decides when a goal the robot does not get closer to has failed,
    // so a far goal the robot keeps driving to is not failed (and blacklisted) after a fixed time.
    pnh.param("goal_timeout", goal_timeout_, 0.0);
    pnh.param("progress_timeout", progress_timeout_, 30.0);
    pnh.param("progress_distance", progress_distance_, 0.5);
    pnh.param<std::string>("plan_topic", plan_topic_, "move_base/plan");
    pnh.param("same_goal_radius", same_goal_radius_, 0.5);
    int confirmations = 2;
    pnh.param("preempt_confirmations", confirmations, 2);
    double slack = 0.1;
    pnh.param("goal_frontier_slack", slack, 0.1);
    watch_ = GoalFrontierWatch(same_goal_radius_, confirmations, slack);
    progress_ = GoalProgressMonitor(progress_timeout_, progress_distance_);
    int max_goal_repeats = 2;
    pnh.param("max_goal_repeats", max_goal_repeats, 2);
    repeated_goals_ = RepeatedGoalDetector(same_goal_radius_, max_goal_repeats);
    pnh.param("preempt_explored_goals", preempt_explored_goals_, true);
    pnh.param("max_request_failures", max_request_failures_, 20);
    pnh.param("move_base_lost_timeout", move_base_lost_timeout_, 10.0);
    pnh.param("shutdown_when_done", shutdown_when_done_, true);
    pnh.param<std::string>("map_frame", map_frame_, "map");
    pnh.param<std::string>("robot_frame", robot_frame_, "base_link");
    pnh.param<std::string>("next_goal_service", next_goal_service_, "/exploration/next_goal");
    pnh.param<std::string>("ground_truth_service", ground_truth_service_, "/simulator/ground_truth");
    pnh.param("ground_truth_wait", ground_truth_wait_, 20.0);
    pnh.param<std::string>("layout_service", layout_service_, "/map_analyzer/predict_layout");
    pnh.param("layout_service_wait", layout_service_wait_, 60.0);
    pnh.param("decision_log", decision_log_, true);
    pnh.param("return_to_start", return_to_start_, false);
    pnh.param("return_timeout", return_timeout_, 600.0);
    // explore_lite's controls: pause / resume, and the frontiers for rviz.
    resume_sub_ = nh_.subscribe("explore/resume", 10, &NavigatorNode::onResume, this);
    frontiers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("explore/frontiers", 1, true);
    map_sub_ = nh_.subscribe("map", 1, &NavigatorNode::onMap, this);
    if (progress_timeout_ > 0.0) plan_sub_ = nh_.subscribe(plan_topic_, 1, &NavigatorNode::onPlan, this);
    gt_sub_ = nh_.subscribe("base_pose_ground_truth", 10, &NavigatorNode::onGroundTruthPose, this);
    status_pub_ = nh_.advertise<explore_msgs::ExplorationStatus>("/exploration/status", 10, true);
    next_goal_client_ = std::make_shared<ros::ServiceClient>(
        nh_.serviceClient<explore_msgs::GetNextGoal>(next_goal_service_, true));
    pause_ = nh_.serviceClient<std_srvs::Empty>("/simulator/pause", true);
    resume_ = nh_.serviceClient<std_srvs::Empty>("/simulator/resume", true);
    pnh.param("lockstep", lockstep_, false);
    pnh.param("lockstep_input_timeout", lockstep_input_timeout_, 10.0);
    if (lockstep_) {
      step_filter_ = LockstepStepFilter(pnh.param<std::string>("lockstep_name", ros::this_node::getName().substr(1)));
      done_pub_ = nh_.advertise<explore_msgs::LockstepDone>("/simulator/step_done", 10, true);
      step_sub_ = nh_.subscribe("/simulator/step", 10, &NavigatorNode::onStep, this);
    }
  }

  void run() {
    if (lockstep_) {
      runLockstep();
      return;
    }
    // Wall rate: simulated time stops while paused in sync mode, and runs many times faster than
    // real time otherwise, so a finished goal is noticed within a few simulated milliseconds.
    ros::WallRate rate(200.0);
    while (ros::ok() && !finished_) {
      step();
      rate.sleep();
    }
  }

  // Called on shutdown (Ctrl-C, a required node died): a run that did not finish is "crashed";
  // one driving back to the start writes its results as they are.
  void finishIfRunning() {
    if (returning_) finishReturn(false);
    if (started_ && !finished_) finish("crashed");
  }

 private:
  // Lockstep (stage_like_sim README "Lockstep"): the steps addressed to the navigator, handled on
  // the main thread one at a time, each answered when everything due at it is done (goal requests
  // included: the clock cannot move meanwhile). After the run it keeps answering, so a stack left
  // running (launch required:=false) goes on.
  void onStep(const explore_msgs::LockstepStep::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(steps_mutex_);
    steps_.push_back(m);
    steps_cv_.notify_all();
  }

  void runLockstep() {
    // Join (the answer for stamp 0) once what needs no simulated time is up (the planner's action
    // server, the ground truth, the layout service; each with its wall limit) and the inputs are
    // connected (/clock, /tf from the simulator and grid_slam, /map, the ground-truth pose): the
    // simulator starts the clock only then, so the run starts at the same step however long they took.
    {
      ros::Subscriber clock = nh_.subscribe("/clock", 1, &ignoreMessage<rosgraph_msgs::Clock>);
      ros::Subscriber tf = nh_.subscribe("/tf", 1, &ignoreMessage<tf2_msgs::TFMessage>);
      while (ros::ok() && !externalPrerequisites()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (!waitWall([&] {
            const bool ok = clock.getNumPublishers() >= 1 && tf.getNumPublishers() >= 2 &&
                            map_sub_.getNumPublishers() >= 1 && gt_sub_.getNumPublishers() >= 1 &&
                            step_sub_.getNumPublishers() >= 1;
            if (!ok)
              waiting("/clock, /tf (" + std::to_string(tf.getNumPublishers()) + " of 2 publishers), /map, " +
                      "/base_pose_ground_truth and /simulator/step to connect");
            return ok;
          }, 60.0))
        ROS_ERROR("navigator: lockstep: inputs still not connected after 60 s; joining anyway");
      explore_msgs::LockstepDone hello;
      hello.consumer = step_filter_.name();
      done_pub_.publish(hello);
    }
    while (ros::ok() && !(finished_ && shutdown_when_done_)) {
      explore_msgs::LockstepStep::ConstPtr m;
      {
        std::unique_lock<std::mutex> lock(steps_mutex_);
        steps_cv_.wait_for(lock, std::chrono::milliseconds(100), [&] { return !steps_.empty(); });
        if (steps_.empty()) continue;
        m = steps_.front();
        steps_.pop_front();
      }
      const std::int64_t k = static_cast<std::int64_t>(m->stamp.toNSec());
      if (!step_filter_.accept(k, m->consumers)) continue;
      if (!finished_) handleLockstepStep(*m);
      explore_msgs::LockstepDone d;
      d.consumer = step_filter_.name();
      d.stamp = m->stamp;
      std::uint64_t next = 0;
      if (nextStepNeeded(&next)) {
        d.keys.push_back("next_step");
        d.values.push_back(next);
      }
      done_pub_.publish(d);
      step_filter_.answered(k);
    }
  }

  void handleLockstepStep(const explore_msgs::LockstepStep& m) {
    step_time_ = m.stamp;
    lockstep_timeouts_ = m.timeouts;
    LockstepView view;
    for (const auto& d : m.done) view.add(d.consumer, d.keys, d.values);
    view_ = view;
    if (!waitWall([&] { return ros::Time::now() >= m.stamp; }, lockstep_input_timeout_))
      ROS_ERROR("navigator: /clock did not reach the step at %.3f s", m.stamp.toSec());
    // What the simulator and grid_slam published with this step must be in before anything is measured.
    if (m.odom && !waitWall([&] {
          std::lock_guard<std::mutex> lock(data_mutex_);
          return last_truth_ && last_truth_->header.stamp >= m.stamp;
        }, lockstep_input_timeout_))
      ROS_ERROR("navigator: /base_pose_ground_truth of the step at %.3f s did not arrive", m.stamp.toSec());
    const std::uint64_t map_ns = view.max("map_stamp");
    if (map_ns > 0 && !waitWall([&] {
          std::lock_guard<std::mutex> lock(data_mutex_);
          return map_ && map_->header.stamp.toNSec() >= map_ns;
        }, lockstep_input_timeout_))
      ROS_ERROR("navigator: the /map announced by grid_slam for the step at %.3f s did not arrive", m.stamp.toSec());
    if (!started_ && !initialize()) return;  // the first step with a map
    step();
  }

  // The earliest step the navigator needs next (stamp in ns), so the simulator can pass the others:
  // its next sample, the time limit, the current goal's timeout and frontier check, a retry. A goal
  // finishing needs no wish (the planner's control cycles are released anyway). False before the
  // start: every step. 1 us early, so float rounding never skips the step the check would fire at.
  bool nextStepNeeded(std::uint64_t* stamp_ns) const {
    if (finished_) {
      *stamp_ns = ~std::uint64_t{0};
      return true;
    }
    if (!started_) return false;
    double next = last_sample_ + sample_period_;
    if (time_limit_ > 0.0) next = std::min(next, time_limit_);
    if (current_goal_) {
      next = std::min(next, goal_sent_sim_ + goal_timeout_);
      next = std::min(next, std::max(last_response_sim_, goal_sent_sim_) + replan_period_);
    } else if (!pending_goal_) {
      next = std::min(next, retry_after_sim_);  // idle: the next request
    }
    const ros::Time at = start_time_ + ros::Duration(std::max(0.0, next - 1e-6));
    *stamp_ns = at.toNSec();
    return true;
  }

  // Simulated time now: the step being handled in lockstep (ros::Time::now() equals it, but the
  // step is what the run is measured in).
  ros::Time simNow() const { return lockstep_ ? step_time_ : ros::Time::now(); }

  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(data_mutex_);
    map_ = msg;
    ++map_count_;
  }
  // The planner's newest global path: its length is the distance still to drive (progress_timeout).
  void onPlan(const nav_msgs::Path::ConstPtr& msg) {
    std::vector<Point2> path;
    path.reserve(msg->poses.size());
    for (const auto& p : msg->poses) path.push_back({p.pose.position.x, p.pose.position.y});
    std::lock_guard<std::mutex> lock(data_mutex_);
    plan_ = std::move(path);
    plan_stamp_ = msg->header.stamp;
    plan_end_.reset();
    if (!msg->poses.empty()) plan_end_ = msg->poses.back().pose.position;
  }
  // explore/resume (std_msgs/Bool): false pauses (the goal is cancelled, no goal is sent), true resumes.
  void onResume(const std_msgs::Bool::ConstPtr& msg) { pause_requested_ = !msg->data; }

  void onGroundTruthPose(const nav_msgs::Odometry::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(data_mutex_);
    distance_.update(msg->pose.pose.position.x, msg->pose.pose.position.y);
    last_truth_ = msg;
  }

  // SLAM pose error at the newest ground-truth stamp (tf at that same stamp; skipped while the
  // transform is not there yet).
  void sampleLocalization() {
    nav_msgs::Odometry::ConstPtr truth;
    {
      std::lock_guard<std::mutex> lock(data_mutex_);
      truth = last_truth_;
    }
    if (!start_in_world_ || !truth || truth->header.stamp == last_truth_stamp_) return;
    if (lockstep_) waitWall([&] { return tf_buffer_.canTransform(map_frame_, robot_frame_, truth->header.stamp); },
                            lockstep_input_timeout_);
    try {
      const auto t = tf_buffer_.lookupTransform(map_frame_, robot_frame_, truth->header.stamp);
      const auto& p = truth->pose.pose;
      const Pose2 true_in_map =
          worldToStartFrame(*start_in_world_, Pose2{p.position.x, p.position.y, yawOf(p.orientation)});
      localization_.add(true_in_map,
                        Pose2{t.transform.translation.x, t.transform.translation.y, yawOf(t.transform.rotation)});
      last_truth_stamp_ = truth->header.stamp;
    } catch (const tf2::TransformException&) {
    }
  }

  void measureMapAlignment() {
    nav_msgs::OccupancyGrid::ConstPtr map;
    {
      std::lock_guard<std::mutex> lock(data_mutex_);
      map = map_;
    }
    GridMap grid;
    std::string error;
    if (!alignment_ || !map || !toGridMap(*map, &grid, &error)) return;
    const MapAlignment a = alignment_->measure(grid);
    if (a.occupied_cells == 0) return;  // no wall mapped: nothing to align (stays null)
    summary_.map_alignment = a;
    ROS_INFO("navigator: %zu occupied map cells, %.1f %% within one cell of a true wall", summary_.map_alignment->occupied_cells,
             100.0 * summary_.map_alignment->within_1_cell);
  }

  bool robotPose(geometry_msgs::PoseStamped* pose) {
    try {
      // In lockstep the pose at the step exactly (grid_slam's map -> odom of this step, the simulator's odometry).
      const ros::Time at = lockstep_ ? step_time_ : ros::Time(0);
      if (lockstep_)
        waitWall([&] { return tf_buffer_.canTransform(map_frame_, robot_frame_, at); }, lockstep_input_timeout_);
      const auto t = tf_buffer_.lookupTransform(map_frame_, robot_frame_, at);
      pose->header.frame_id = map_frame_;
      pose->header.stamp = t.header.stamp;
      pose->pose.position.x = t.transform.translation.x;
      pose->pose.position.y = t.transform.translation.y;
      pose->pose.orientation = t.transform.rotation;
      return true;
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(5.0, "navigator: no %s -> %s transform yet: %s", map_frame_.c_str(), robot_frame_.c_str(), e.what());
      return false;
    }
  }

  bool initialize() {
    if (init_wall_ < 0) init_wall_ = wallNow();
    {
      std::lock_guard<std::mutex> lock(data_mutex_);
      if (!map_) {
        ROS_INFO_THROTTLE(5.0, "navigator: waiting for /map");
        return false;
      }
    }
    geometry_msgs::PoseStamped pose;
    if (!robotPose(&pose)) return false;
    if (!externalPrerequisites()) return false;
    start_time_ = simNow();
    start_wall_ = wallNow();
    start_pose_ = pose;  // where ~return_to_start drives back to (map frame)
    started_ = true;
    ROS_INFO("navigator: exploring with strategy %s (sync %s%s, time limit %.0f s)", summary_.strategy.c_str(),
             sync_ ? "on" : "off", lockstep_ ? ", lockstep" : "", time_limit_);
    return true;
  }

  // Logged at most every 5 wall s: ROS_INFO_THROTTLE counts in simulated time, which stands still
  // (lockstep before the start, sync pauses).
  void waiting(const std::string& what) {
    if (wallNow() - last_wait_log_ < 5.0) return;
    last_wait_log_ = wallNow();
    ROS_INFO("navigator: waiting for %s", what.c_str());
  }

  // The nodes the run needs that do not depend on simulated time: move_base's action server, the
  // simulator's ground truth, the layout service (each with its wall-clock limit).
  bool externalPrerequisites() {
    if (init_wall_ < 0) init_wall_ = wallNow();
    if (!move_base_.isServerConnected()) {
      waiting("the move_base action server");
      return false;
    }
    if (!meter_) {
      explore_msgs::GetGroundTruth gt;
      if (ros::service::exists(ground_truth_service_, false) && ros::service::call(ground_truth_service_, gt)) {
        GridMap reachable;
        std::string error;
        if (toGridMap(gt.response.reachable, &reachable, &error)) {
          const auto& p = gt.response.start_pose;
          start_in_world_ = Pose2{p.position.x, p.position.y, yawOf(p.orientation)};
          meter_.emplace(reachable, *start_in_world_);
          alignment_.emplace(reachable, *start_in_world_);
          ROS_INFO("navigator: ground truth has %zu reachable cells (%.1f m^2)", meter_->reachableCells(),
                   gt.response.reachable_area_m2);
        } else {
          ROS_ERROR("navigator: unusable ground truth from %s: %s", ground_truth_service_.c_str(), error.c_str());
        }
      }
      if (!meter_) {
        if (wallNow() - init_wall_ < ground_truth_wait_) {
          waiting(ground_truth_service_);
          return false;
        }
        ROS_WARN_ONCE("navigator: no ground truth (%s); explored_pct will stay 0", ground_truth_service_.c_str());
      }
    }
    // The layout strategies would only fall back while the analyzer is still starting (its Python
    // imports take seconds), so wait for it, up to ~layout_service_wait.
    if (strategyUsesLayout(summary_.strategy) && !ros::service::exists(layout_service_, false)) {
      if (wallNow() - init_wall_ < layout_service_wait_) {
        waiting(layout_service_);
        return false;
      }
      ROS_WARN_ONCE("navigator: %s is not up after %.0f s; starting anyway (nbv fallbacks)", layout_service_.c_str(),
                    layout_service_wait_);
    }
    return true;
  }

  // Simulated seconds since the start; frozen once the run is over (finish() may wait for a call).
  double simElapsed() const { return end_elapsed_ >= 0.0 ? end_elapsed_ : (simNow() - start_time_).toSec(); }

  // Simulated time, distance and explored % now (the explored % of the newest /map).
  RunMoment measureNow() {
    nav_msgs::OccupancyGrid::ConstPtr map;
    double d;
    {
      std::lock_guard<std::mutex> lock(data_mutex_);
      map = map_;
      d = distance_.distance();
    }
    // The explored share only changes with a new /map; at high real-time factors several samples
    // fall between two maps, and converting a large map and testing every reachable cell is not free.
    if (map != pct_map_) {
      double pct = 0.0;
      if (meter_ && map) {
        GridMap grid;
        std::string error;
        if (toGridMap(*map, &grid, &error)) pct = meter_->exploredPct(grid);
      }
      last_pct_ = pct;
      pct_map_ = map;
    }
    return {std::max(0.0, simElapsed()), d, last_pct_};
  }

  void sample(const std::string& state, const RunMoment* moment = nullptr) {
    const RunMoment now = moment ? *moment : measureNow();
    const double t = now.sim_time_s, d = now.distance_m, pct = now.explored_pct;
    sampleLocalization();
    record_.addSample({t, d, pct, summary_.goals_selected, summary_.goals_failed});
    last_sample_ = t;
    explore_msgs::ExplorationStatus s;
    s.header.stamp = simNow();
    s.state = state;
    s.strategy = summary_.strategy;
    s.explored_pct = pct;
    s.distance_m = d;
    s.goals_selected = summary_.goals_selected;
    s.goals_failed = summary_.goals_failed;
    s.layout_calls = summary_.layout_calls;
    s.fallbacks = summary_.fallbacks;
    s.termination = summary_.termination;
    status_pub_.publish(s);
  }

  // Persistent connections: a pause/resume pair per goal request would otherwise cost two master
  // look-ups and two TCP connections each time, all while the simulated time stands still. A broken
  // connection (simulator restarted) is re-opened once.
  void callSim(ros::ServiceClient& c) {
    std_srvs::Empty e;
    if (c.isValid() && c.call(e)) return;
    c = nh_.serviceClient<std_srvs::Empty>(c.getService(), true);
    if (c.exists() && !c.call(e)) ROS_WARN("navigator: %s failed", c.getService().c_str());
  }

  void startRequest(bool frontiers_only) {
    if (finished_ || returning_) return;  // the exploration is over: no request may pause the clock
    GoalRequestResult job;
    job.srv.request.frontiers_only = frontiers_only;
    {
      std::lock_guard<std::mutex> lock(data_mutex_);
      job.srv.request.map = *map_;
      job.map_count = map_count_;
    }
    if (!robotPose(&job.srv.request.robot_pose)) return;
    job.srv.request.blacklist = blacklist_;
    job.srv.request.strategy = summary_.strategy;
    if (sync_) callSim(pause_);  // SPEC §4 item 7: simulated time stands still while the goal is computed
    // One persistent connection, re-opened when it broke (exploration restarted); only one request
    // runs at a time, so the async task owns the client while it runs.
    auto client = next_goal_client_;
    ros::NodeHandle nh = nh_;
    const std::string service = next_goal_service_;
    request_ = std::async(std::launch::async, [job, client, nh, service]() mutable {
      if (client->isValid() && client->call(job.srv)) {
        job.ok = true;
        return job;
      }
      *client = nh.serviceClient<explore_msgs::GetNextGoal>(service, true);
      job.ok = client->exists() && client->call(job.srv);
      return job;
    });
  }

  // Lockstep: the planner is idle during the navigator's stage; once it has accepted the goal it
  // works on it from the next step, in every run.
  void submitGoal(const move_base_msgs::MoveBaseGoal& g) {
    move_base_.sendGoal(g);
    ++goals_sent_;
    if (lockstep_ && !waitWall([&] { return move_base_.getState() != actionlib::SimpleClientGoalState::PENDING; },
                               lockstep_input_timeout_))
      ROS_ERROR("navigator: move_base did not accept goal %llu within %.0f s",
                static_cast<unsigned long long>(goals_sent_), lockstep_input_timeout_);
  }

  void sendGoal(const geometry_msgs::PoseStamped& goal, const std::optional<GoalChoice>& choice,
                double frontier_distance = -1.0) {
    move_base_msgs::MoveBaseGoal g;
    g.target_pose = goal;
    g.target_pose.header.stamp = simNow();
    submitGoal(g);
    sent_stamp_ = g.target_pose.header.stamp;
    current_goal_ = goal;
    current_choice_ = choice;
    goal_sent_sim_ = simElapsed();
    watch_.reset(frontier_distance);
    no_progress_ = false;
    progress_on_plan_ = false;
    progress_.start(goal_sent_sim_, std::numeric_limits<double>::infinity());
    ++summary_.goals_selected;
    ROS_INFO("navigator: goal %u -> (%.2f, %.2f)", summary_.goals_selected, goal.pose.position.x, goal.pose.position.y);
  }

  bool isBlacklisted(const geometry_msgs::Point& p) const {
    for (const auto& b : blacklist_)
      if (dist(b, p) < same_goal_radius_) return true;
    return false;
  }

  void handleResponse(GoalRequestResult job) {
    looked_map_count_ = job.map_count;
    if (job.ok) publishFrontiers(job.srv.response);
    if (job.ok && job.srv.request.frontiers_only) {
      handleFrontierCheck(job.srv.response);
      return;
    }
    if (sync_) callSim(resume_);
    if (!job.ok) {
      ++request_failures_;
      ROS_WARN("navigator: %s call failed (%d in a row)", next_goal_service_.c_str(), request_failures_);
      retry_after_wall_ = wallNow() + 1.0;
      retry_after_sim_ = simElapsed() + 1.0;
      if (request_failures_ >= max_request_failures_) finish("crashed");
      return;
    }
    request_failures_ = 0;
    const auto& res = job.srv.response;
    // summary.json frontiers_dropped: the frontier rules' drops, summed over the goal requests.
    for (const auto& p : res.dropped_properties) ++summary_.frontiers_dropped[p.dropped_reason];
    if (res.layout_latency_s >= 0.0) {
      ++summary_.layout_calls;
      record_.addLayoutLatency(res.layout_latency_s);
    }
    if (res.fallback) ++summary_.fallbacks;
    // Measured as layout_es's early stop is at termination, so a *with L* run shows when and where
    // ES (§4.4) would have ended it (summary.json layout_early_stop_first).
    if (res.layout_early_stop && !record_.layoutEarlyStopFirst()) {
      record_.addLayoutEarlyStop(measureNow());
      ROS_INFO("navigator: the layout's early-stop rule holds for the first time (%.1f s, %.1f %% explored)",
               record_.layoutEarlyStopFirst()->sim_time_s, record_.layoutEarlyStopFirst()->explored_pct);
    }
    last_response_sim_ = simElapsed();
    if (res.status == explore_msgs::GetNextGoal::Response::EARLY_STOP) {
      logGoalRequest(job, choiceOf(job), "finished");
      finish("early_stop");
      return;
    }
    if (res.status == explore_msgs::GetNextGoal::Response::NO_FRONTIERS) {
      if (current_goal_) {
        // The map seen while driving has no frontier left: stop and ask once more from where we are.
        logGoalRequest(job, choiceOf(job), "preempted_current");
        preemptCurrentGoal();
        return;
      }
      logGoalRequest(job, choiceOf(job), "finished");
      finish("no_frontiers");
      return;
    }
    const geometry_msgs::PoseStamped& goal = res.goal;
    const GoalChoice choice = choiceOf(job);
    const double frontier_distance = chosenFrontierDistance(res);
    if (paused_ || pause_requested_) {
      logGoalRequest(job, choice, "paused");  // asked before the pause: no goal is sent while paused
      return;
    }
    if (!current_goal_) {
      logGoalRequest(job, choice, "sent");
      sendGoal(goal, choice, frontier_distance);
      return;
    }
    if (dist(goal.pose.position, current_goal_->pose.position) < same_goal_radius_) {
      logGoalRequest(job, choice, "same_target");
      return;
    }
    if (preempt_explored_goals_ && currentGoalFrontierGone(res.frontiers)) {
      ROS_INFO("navigator: the current goal's frontier is explored; switching goal");
      logGoalRequest(job, choice, "preempted_current_and_sent");
      preemptCurrentGoal();
      sendGoal(goal, choice, frontier_distance);
      return;
    }
    logGoalRequest(job, choice, "pending");
    pending_goal_ = goal;  // thesis §5.3: stored until the current goal is finished
    pending_choice_ = choice;
    pending_frontier_distance_ = frontier_distance;
  }

  // explore/frontiers: every frontier of the newest answer as points, the chosen one green, the
  // others blue, the ones the frontier rules dropped red (namespace "dropped").
  void publishFrontiers(const explore_msgs::GetNextGoal::Response& res) {
    visualization_msgs::MarkerArray arr;
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    arr.markers.push_back(clear);
    auto add = [&](const std::string& ns, int id, const explore_msgs::Frontier& f, float r, float g, float b) {
      visualization_msgs::Marker m;
      m.header.frame_id = res.goal.header.frame_id.empty() ? map_frame_ : res.goal.header.frame_id;
      m.header.stamp = simNow();
      m.ns = ns;
      m.id = id;
      m.type = visualization_msgs::Marker::POINTS;
      m.action = visualization_msgs::Marker::ADD;
      m.pose.orientation.w = 1.0;
      m.scale.x = m.scale.y = 0.1;
      m.color.r = r;
      m.color.g = g;
      m.color.b = b;
      m.color.a = 1.0;
      m.points = f.cells;
      arr.markers.push_back(m);
    };
    for (std::size_t k = 0; k < res.frontiers.size(); ++k) {
      const bool chosen = static_cast<int>(res.frontiers[k].id) == res.chosen_frontier_id;
      add("frontiers", static_cast<int>(k), res.frontiers[k], 0.0f, chosen ? 1.0f : 0.4f, chosen ? 0.0f : 1.0f);
    }
    for (std::size_t k = 0; k < res.dropped_frontiers.size(); ++k) add("dropped", static_cast<int>(k), res.dropped_frontiers[k], 1.0f, 0.1f, 0.1f);
    frontiers_pub_.publish(arr);
  }

  // Applies a pause / resume asked for on explore/resume; true when the state changed.
  bool updatePause() {
    const bool want = pause_requested_;
    if (want == paused_) return false;
    paused_ = want;
    if (paused_) {
      if (current_goal_) preemptCurrentGoal();
      pending_goal_.reset();
      ROS_INFO("navigator: paused (explore/resume false)");
    } else {
      ROS_INFO("navigator: resumed");
    }
    sample(paused_ ? "paused" : "computing_goal");
    return true;
  }

  // The goal's distance to the nearest cell of the frontier it was chosen for (GoalFrontierWatch).
  static double chosenFrontierDistance(const explore_msgs::GetNextGoal::Response& res) {
    double best = -1.0;
    for (const auto& f : res.frontiers) {
      if (static_cast<int>(f.id) != res.chosen_frontier_id) continue;
      for (const auto& c : f.cells) {
        const double d = dist(c, res.goal.pose.position);
        if (best < 0.0 || d < best) best = d;
      }
    }
    return best;
  }

  // How the response's goal was chosen (goals.csv's GoalChoice columns): now, and its frontier's
  // properties when the exploration node measured them.
  GoalChoice choiceOf(const GoalRequestResult& job) {
    const auto& res = job.srv.response;
    const RunMoment now = measureNow();
    GoalChoice c;
    c.sim_time_s = now.sim_time_s;
    c.explored_pct = now.explored_pct;
    c.straight_distance_m = dist(res.goal.pose.position, job.srv.request.robot_pose.pose.position);
    for (std::size_t k = 0; k < res.frontiers.size(); ++k) {
      if (static_cast<int>(res.frontiers[k].id) != res.chosen_frontier_id) continue;
      c.frontier_cells = static_cast<int>(res.frontiers[k].cells.size());
      c.frontier_size_m = c.frontier_cells * job.srv.request.map.info.resolution;
      if (k < res.gains.size()) c.gain = res.gains[k].gain;
      if (k < res.properties.size()) {
        const auto& p = res.properties[k];
        c.straight_distance_m = p.straight_distance_m;
        c.path_distance_m = p.path_distance_m;
        c.unknown_cells = static_cast<int>(p.unknown_cells);
        c.unknown_pocket_cells = static_cast<int>(p.unknown_pocket_cells);
        c.clearance_m = p.clearance_m;
        c.footprint_reachable = p.footprint_reachable ? 1 : 0;
        c.visible_unknown_m2 = p.visible_unknown_m2;
      }
    }
    return c;
  }

  // decisions.jsonl: the request's frontiers and what became of its answer, with a map crop around the goal.
  void logGoalRequest(const GoalRequestResult& job, const GoalChoice& choice, const std::string& action) {
    if (!decision_log_) return;
    const auto& req = job.srv.request;
    const auto& res = job.srv.response;
    GoalRequestEntry e;
    e.sim_time_s = choice.sim_time_s;
    e.explored_pct = choice.explored_pct;
    e.robot = {req.robot_pose.pose.position.x, req.robot_pose.pose.position.y};
    e.status = res.status == explore_msgs::GetNextGoal::Response::GOAL
                   ? "GOAL"
                   : (res.status == explore_msgs::GetNextGoal::Response::EARLY_STOP ? "EARLY_STOP" : "NO_FRONTIERS");
    e.action = action;
    e.chosen_frontier_id = res.chosen_frontier_id;
    e.goal = {res.goal.pose.position.x, res.goal.pose.position.y};
    for (std::size_t k = 0; k < res.frontiers.size(); ++k) {
      LoggedFrontier f;
      if (k < res.properties.size()) {
        f.properties = fromPropertiesMsg(res.properties[k]);
        f.dropped_reason = res.properties[k].dropped_reason;
      } else {
        f.properties.frontier_id = static_cast<int>(res.frontiers[k].id);
        f.properties.cells = static_cast<int>(res.frontiers[k].cells.size());
      }
      f.candidate = {res.frontiers[k].candidate.x, res.frontiers[k].candidate.y};
      if (k < res.gains.size()) {
        f.gain = res.gains[k].gain;
        f.utility = res.gains[k].utility;
        f.evaluated = res.gains[k].evaluated;
      }
      e.frontiers.push_back(f);
    }
    for (std::size_t k = 0; k < res.dropped_frontiers.size() && k < res.dropped_properties.size(); ++k) {
      LoggedFrontier f;
      f.properties = fromPropertiesMsg(res.dropped_properties[k]);
      f.dropped_reason = res.dropped_properties[k].dropped_reason;
      f.candidate = {res.dropped_frontiers[k].candidate.x, res.dropped_frontiers[k].candidate.y};
      e.frontiers.push_back(f);
    }
    GridMap grid;
    std::string error;
    Cell centre;
    if (res.status == explore_msgs::GetNextGoal::Response::GOAL && toGridMap(req.map, &grid, &error) &&
        grid.worldToCell(e.goal.x, e.goal.y, &centre)) {
      std::vector<std::pair<Cell, char>> marks;
      Cell c;
      for (const auto& f : res.frontiers)
        for (const auto& p : f.cells)
          if (grid.worldToCell(p.x, p.y, &c)) marks.push_back({c, static_cast<int>(f.id) == res.chosen_frontier_id ? 'F' : 'f'});
      for (const auto& f : res.dropped_frontiers)
        for (const auto& p : f.cells)
          if (grid.worldToCell(p.x, p.y, &c)) marks.push_back({c, 'd'});
      if (grid.worldToCell(e.robot.x, e.robot.y, &c)) marks.push_back({c, 'R'});
      marks.push_back({centre, 'G'});
      e.crop = asciiCrop(grid, centre, 20, marks);
    }
    decisions_.add(e);
  }

  // Cancels the current goal (recorded as preempted) and forgets the pending one.
  void preemptCurrentGoal() {
    cancelAndWait();
    record_.addGoal({simElapsed(), current_goal_->pose.position.x, current_goal_->pose.position.y, "preempted", "",
                     current_choice_});
    current_goal_.reset();
    pending_goal_.reset();
  }

  // One look at the current goal's frontier (GoalFrontierWatch): true once it counts as gone.
  // Every look counts: a check runs either after ~replan_period or on a new /map.
  bool currentGoalFrontierGone(const std::vector<explore_msgs::Frontier>& frontiers) {
    last_look_map_count_ = looked_map_count_;
    return watch_.gone(++looks_, goalToNearestFrontier(frontiers));
  }

  // Current goal to the nearest frontier cell [m]; infinity when there is none.
  double goalToNearestFrontier(const std::vector<explore_msgs::Frontier>& frontiers) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& f : frontiers)
      for (const auto& c : f.cells) best = std::min(best, dist(c, current_goal_->pose.position));
    return best;
  }

  // The answer to a frontiers-only request: when the current goal's frontier is gone (seen while
  // driving) the goal is preempted and the next one is asked for at once, the clock still paused.
  void handleFrontierCheck(const explore_msgs::GetNextGoal::Response& res) {
    request_failures_ = 0;
    last_response_sim_ = simElapsed();
    const bool none = res.status == explore_msgs::GetNextGoal::Response::NO_FRONTIERS;
    // With no frontier left anywhere the goal is gone too (after the same confirmations).
    const bool preempt = current_goal_ && (preempt_explored_goals_ || none) && currentGoalFrontierGone(res.frontiers);
    if (decision_log_ && current_goal_) {
      FrontierCheckEntry e;
      const RunMoment now = measureNow();
      e.sim_time_s = now.sim_time_s;
      e.explored_pct = now.explored_pct;
      e.frontiers = static_cast<int>(res.frontiers.size());
      const double d = goalToNearestFrontier(res.frontiers);
      e.goal_to_frontier_m = std::isfinite(d) ? d : -1.0;
      e.action = preempt ? "preempted" : (watch_.misses() > 0 ? "missing" : "kept");
      decisions_.add(e);
    }
    if (preempt) {
      ROS_INFO("navigator: the current goal's frontier is explored; choosing the next goal");
      preemptCurrentGoal();
      if (!pause_requested_) startRequest(false);
      if (request_.valid()) return;  // still paused; resumed when the goal arrives
    }
    if (sync_) callSim(resume_);
  }

  // Lockstep: the cancel is handled by the planner at once (it is idle during the navigator's stage),
  // so its effect is in before the next step; elsewhere a plain cancel.
  void cancelAndWait() {
    move_base_.cancelGoal();
    if (lockstep_ && !waitWall([&] { return move_base_.getState().isDone(); }, lockstep_input_timeout_))
      ROS_ERROR("navigator: move_base did not confirm the cancel within %.0f s", lockstep_input_timeout_);
  }

  // Done = done at the planner: in lockstep its answer for this step says so (then the result is
  // waited for), not the arrival time of the result.
  bool currentGoalDone() {
    if (!lockstep_) return move_base_.getState().isDone();
    if (!view_.goalFinished(goals_sent_)) return false;
    if (!waitWall([&] { return move_base_.getState().isDone(); }, lockstep_input_timeout_))
      ROS_ERROR("navigator: the planner finished goal %llu but its result did not arrive",
                static_cast<unsigned long long>(goals_sent_));
    return true;
  }

  void checkCurrentGoal() {
    if (!current_goal_) return;
    const bool done = currentGoalDone();
    const auto state = move_base_.getState();
    const bool timed_out = goal_timeout_ > 0.0 && simElapsed() - goal_sent_sim_ > goal_timeout_;
    if (!done && !timed_out && !no_progress_) return;
    std::string outcome = "succeeded", reason;
    if (timed_out && !done) {
      cancelAndWait();
      outcome = "failed";
      reason = "navigator: not reached within the goal timeout";
      ROS_WARN("navigator: goal not reached within %.0f s, counted as a failure", goal_timeout_);
    } else if (no_progress_ && !done) {
      cancelAndWait();
      outcome = "failed";
      reason = "navigator: no progress towards the goal within the progress timeout";
      ROS_WARN("navigator: no progress towards goal (%.2f, %.2f) for %.0f s, counted as a failure",
               current_goal_->pose.position.x, current_goal_->pose.position.y, progress_timeout_);
    } else if (state != actionlib::SimpleClientGoalState::SUCCEEDED) {
      outcome = "failed";  // ABORTED (no path / no progress), REJECTED or LOST (SPEC §4 item 6)
      reason = state.toString() + ": " + state.getText();
      ROS_WARN("navigator: goal (%.2f, %.2f) failed: %s %s", current_goal_->pose.position.x,
               current_goal_->pose.position.y, state.toString().c_str(), state.getText().c_str());
    }
    if (outcome == "failed") {
      ++summary_.goals_failed;
      blacklist_.push_back(current_goal_->pose.position);
    } else if (repeated_goals_.reached({current_goal_->pose.position.x, current_goal_->pose.position.y})) {
      // Reached again and its frontier is still there: it cannot be explored from here.
      blacklist_.push_back(current_goal_->pose.position);
      ++summary_.goals_repeated;
      ROS_WARN("navigator: goal (%.2f, %.2f) reached again without its frontier going away; not chosen again",
               current_goal_->pose.position.x, current_goal_->pose.position.y);
    }
    record_.addGoal({simElapsed(), current_goal_->pose.position.x, current_goal_->pose.position.y, outcome, reason,
                     current_choice_});
    const geometry_msgs::Point finished = current_goal_->pose.position;
    current_goal_.reset();
    if (pending_goal_) {
      const auto next = *pending_goal_;
      pending_goal_.reset();
      if (dist(next.pose.position, finished) >= same_goal_radius_ && !isBlacklisted(next.pose.position))
        sendGoal(next, pending_choice_, pending_frontier_distance_);
    }
  }

  void step() {
    if (!started_ && !initialize()) return;
    if (returning_) {
      stepReturn();
      return;
    }
    if (simElapsed() - last_sample_ >= sample_period_)
      sample(paused_ ? "paused" : (current_goal_ ? "exploring" : "computing_goal"));
    if (time_limit_ > 0.0 && simElapsed() >= time_limit_) {
      finish("time_limit");
      return;
    }
    // A dead move_base would leave goals pending forever: end the run as crashed instead.
    if (!move_base_.isServerConnected()) {
      if (move_base_lost_wall_ < 0) move_base_lost_wall_ = wallNow();
      if (wallNow() - move_base_lost_wall_ > move_base_lost_timeout_) {
        ROS_ERROR("navigator: the move_base action server is gone for %.0f s", move_base_lost_timeout_);
        finish("crashed");
        return;
      }
    } else {
      move_base_lost_wall_ = -1;
    }
    if (current_goal_ && progress_.enabled() && simElapsed() - last_progress_check_ >= sample_period_) checkProgress();
    checkCurrentGoal();
    if (lockstep_) {
      // explore/resume is applied at a step: no request is in flight between steps.
      if (updatePause() || paused_) return;
      // Every request due at this step is made and answered before the step is: the clock cannot
      // move meanwhile, so goals never depend on how long they took to compute.
      for (int n = 0; n < 8 && !finished_; ++n) {
        if (!request_.valid()) {
          if (simElapsed() < retry_after_sim_) return;
          startNextRequest();
          if (!request_.valid()) return;
        }
        handleResponse(request_.get());
      }
      return;
    }
    if (request_.valid()) {
      if (request_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
      handleResponse(request_.get());
      if (finished_ || returning_ || request_.valid()) return;  // a frontier check may have started the next request
    }
    if (updatePause() || paused_) return;
    if (wallNow() < retry_after_wall_) return;
    startNextRequest();
  }

  void startNextRequest() {
    const bool idle = !current_goal_ && !pending_goal_;
    // While driving, keep one fresh goal in reserve (asynchronous request, thesis §5.3), or, with
    // ~precompute_next_goal off, only check that the current goal's frontier is still there.
    const bool refresh = current_goal_ && simElapsed() - std::max(last_response_sim_, goal_sent_sim_) >= replan_period_;
    // The goal's frontier was missing at the last look: look again at the next map rather than
    // after a whole ~replan_period, so confirming it is gone costs about one map update.
    bool recheck = false;
    if (current_goal_ && watch_.misses() > 0) {
      std::lock_guard<std::mutex> lock(data_mutex_);
      recheck = map_count_ != last_look_map_count_;
    }
    if (idle) startRequest(false);
    else if (refresh || recheck) startRequest(!precompute_next_goal_);
  }

  // ~progress_timeout: the distance still to drive is measured along the planner's newest path to
  // this goal when there is one (its end near the goal, planned after the goal was sent), else the
  // straight line.
  void checkProgress() {
    last_progress_check_ = simElapsed();
    geometry_msgs::PoseStamped pose;
    if (!robotPose(&pose)) return;
    const Point2 robot{pose.pose.position.x, pose.pose.position.y};
    double remaining = -1.0;
    {
      std::lock_guard<std::mutex> lock(data_mutex_);
      if (plan_end_ && plan_stamp_ >= sent_stamp_ && dist(*plan_end_, current_goal_->pose.position) < 0.5)
        remaining = remainingAlongPath(plan_, robot);
    }
    if (remaining >= 0.0 && !progress_on_plan_) {
      progress_on_plan_ = true;  // from the straight line to the path: a new baseline, not a stall
      progress_.start(simElapsed(), remaining);
    }
    if (remaining < 0.0) remaining = dist(pose.pose.position, current_goal_->pose.position);
    if (progress_.stalled(simElapsed(), remaining)) no_progress_ = true;
  }

  void finish(const std::string& reason) {
    if (finished_ || returning_) return;
    end_elapsed_ = started_ ? std::max(0.0, simElapsed()) : 0.0;
    if (request_.valid()) {
      request_.wait_for(std::chrono::seconds(5));
    }
    summary_.lockstep = lockstep_;
    summary_.scans_dropped = static_cast<long long>(view_.scansDropped());
    summary_.lockstep_timeouts = lockstep_timeouts_;
    if (sync_) callSim(resume_);
    if (current_goal_) {
      cancelAndWait();
      record_.addGoal({simElapsed(), current_goal_->pose.position.x, current_goal_->pose.position.y, "preempted", "",
                       current_choice_});
      current_goal_.reset();
    }
    summary_.termination = reason;
    // The exploration's measurements end here; the drive back is not part of them.
    final_moment_ = measureNow();
    if (return_to_start_ && start_pose_ && (reason == "no_frontiers" || reason == "early_stop")) {
      returning_ = true;
      move_base_msgs::MoveBaseGoal g;
      g.target_pose = *start_pose_;
      g.target_pose.header.stamp = simNow();
      submitGoal(g);
      return_progress_ = GoalProgressMonitor(progress_timeout_ > 0.0 ? progress_timeout_ : 30.0, progress_distance_);
      return_progress_.start((simNow() - start_time_).toSec(), std::numeric_limits<double>::infinity());
      ROS_INFO("navigator: %s; returning to the start (%.2f, %.2f)", reason.c_str(), start_pose_->pose.position.x,
               start_pose_->pose.position.y);
      explore_msgs::ExplorationStatus st;
      st.header.stamp = simNow();
      st.state = "returning";
      st.strategy = summary_.strategy;
      st.explored_pct = final_moment_.explored_pct;
      status_pub_.publish(st);
      return;
    }
    finalize();
  }

  // ~return_to_start: drive back to the start pose after the exploration ended (explore_lite's
  // return_to_init); the results are written once there (or when it cannot get there).
  void stepReturn() {
    const double now = (simNow() - start_time_).toSec();
    geometry_msgs::PoseStamped pose;
    const bool have_pose = robotPose(&pose);
    const double remaining = have_pose ? dist(pose.pose.position, start_pose_->pose.position) : -1.0;
    if (currentGoalDone()) {
      finishReturn(move_base_.getState() == actionlib::SimpleClientGoalState::SUCCEEDED);
      return;
    }
    const bool stalled = have_pose && return_progress_.stalled(now, remaining);
    if (stalled || now - end_elapsed_ > return_timeout_ || !move_base_.isServerConnected()) {
      cancelAndWait();
      finishReturn(false);
    }
  }

  void finishReturn(bool succeeded) {
    if (!returning_) return;
    returning_ = false;
    geometry_msgs::PoseStamped pose;
    ReturnToStart r;
    r.reached = succeeded;
    r.sim_time_s = (simNow() - start_time_).toSec();
    if (robotPose(&pose)) r.distance_m = dist(pose.pose.position, start_pose_->pose.position);
    summary_.return_to_start = r;
    ROS_INFO("navigator: back at the start %s (%.2f m from it)", succeeded ? "(reached)" : "(not reached)", r.distance_m);
    finalize();
  }

  void finalize() {
    finished_ = true;
    sample("finished", &final_moment_);
    summary_.sim_time_s = std::max(0.0, simElapsed());
    summary_.distance_m = final_moment_.distance_m;
    summary_.explored_pct = final_moment_.explored_pct;
    summary_.wall_time_s = wallNow() - start_wall_;
    summary_.localization = localization_.summary();
    measureMapAlignment();
    ROS_INFO("navigator: finished (%s): %.1f s, %.1f m, %.1f %% explored, %u/%u goals failed, %u fallbacks", summary_.termination.c_str(),
             summary_.sim_time_s, summary_.distance_m, summary_.explored_pct, summary_.goals_failed,
             summary_.goals_selected, summary_.fallbacks);
    if (!results_dir_.empty()) {
      if (!makeDirs(results_dir_) || !writeSummaryJson(results_dir_ + "/summary.json", summary_, record_) ||
          !record_.writeTimeseriesCsv(results_dir_ + "/timeseries.csv") ||
          !writeGoalsCsv(results_dir_ + "/goals.csv", record_) ||
          (decision_log_ && !decisions_.write(results_dir_ + "/decisions.jsonl")))
        ROS_ERROR("navigator: could not write the results to %s", results_dir_.c_str());
      else
        ROS_INFO("navigator: results written to %s", results_dir_.c_str());
    }
  }

 public:
  bool finished() const { return finished_; }
  bool shutdownWhenDone() const { return shutdown_when_done_; }

 private:
  ros::NodeHandle nh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  MoveBaseClient move_base_;
  ros::Subscriber map_sub_, gt_sub_;
  ros::Publisher status_pub_;
  ros::ServiceClient pause_, resume_;
  std::shared_ptr<ros::ServiceClient> next_goal_client_;

  std::string map_frame_, robot_frame_, next_goal_service_, ground_truth_service_, results_dir_;
  bool sync_ = false, preempt_explored_goals_ = true, shutdown_when_done_ = true;
  bool precompute_next_goal_ = false;
  double time_limit_ = 0, sample_period_ = 1, replan_period_ = 5, goal_timeout_ = 180, same_goal_radius_ = 0.5;
  double ground_truth_wait_ = 20, layout_service_wait_ = 60;
  std::string layout_service_;
  int max_request_failures_ = 20;

  std::mutex data_mutex_;
  nav_msgs::OccupancyGrid::ConstPtr map_;
  nav_msgs::OccupancyGrid::ConstPtr pct_map_;  // the map last_pct_ was measured on
  DistanceMeter distance_;
  std::optional<ExploredAreaMeter> meter_;
  std::optional<MapAlignmentMeter> alignment_;
  std::optional<Pose2> start_in_world_;
  nav_msgs::Odometry::ConstPtr last_truth_;
  ros::Time last_truth_stamp_;
  LocalizationErrorStats localization_;
  RepeatedGoalDetector repeated_goals_;

  bool started_ = false;
  std::atomic<bool> finished_{false};
  double init_wall_ = -1, start_wall_ = 0, last_sample_ = -1e9, last_pct_ = 0;
  ros::Time start_time_;
  std::future<GoalRequestResult> request_;
  double move_base_lost_wall_ = -1, move_base_lost_timeout_ = 10;
  double end_elapsed_ = -1, last_response_sim_ = 0, goal_sent_sim_ = 0, retry_after_wall_ = 0;
  int request_failures_ = 0;
  std::optional<geometry_msgs::PoseStamped> current_goal_, pending_goal_;
  std::optional<GoalChoice> current_choice_, pending_choice_;
  double pending_frontier_distance_ = -1.0;
  GoalFrontierWatch watch_;
  unsigned long looks_ = 0, map_count_ = 0, looked_map_count_ = 0, last_look_map_count_ = 0;
  GoalProgressMonitor progress_;
  bool no_progress_ = false, progress_on_plan_ = false;
  double progress_timeout_ = 30, progress_distance_ = 0.5, last_progress_check_ = -1e9;
  std::string plan_topic_;
  ros::Subscriber plan_sub_;
  std::vector<Point2> plan_;
  ros::Time plan_stamp_, sent_stamp_;
  std::optional<geometry_msgs::Point> plan_end_;
  bool decision_log_ = true;
  DecisionLog decisions_;
  std::vector<geometry_msgs::Point> blacklist_;
  RunSummary summary_;
  ExplorationRecord record_;
  // explore_lite-style controls
  ros::Subscriber resume_sub_;
  ros::Publisher frontiers_pub_;
  std::atomic<bool> pause_requested_{false};
  bool paused_ = false, return_to_start_ = false, returning_ = false;
  double return_timeout_ = 600;
  std::optional<geometry_msgs::PoseStamped> start_pose_;
  GoalProgressMonitor return_progress_;
  RunMoment final_moment_;

  // Lockstep (stage_like_sim README "Lockstep").
  bool lockstep_ = false;
  double lockstep_input_timeout_ = 10.0;
  LockstepStepFilter step_filter_;
  LockstepView view_;            // what grid_slam and the planner announced for the current step
  ros::Time step_time_;
  unsigned lockstep_timeouts_ = 0;
  std::uint64_t goals_sent_ = 0;
  double retry_after_sim_ = 0;
  double last_wait_log_ = -1e9;
  ros::Publisher done_pub_;
  ros::Subscriber step_sub_;
  std::mutex steps_mutex_;
  std::condition_variable steps_cv_;
  std::deque<explore_msgs::LockstepStep::ConstPtr> steps_;
};

}  // namespace partial_map

int main(int argc, char** argv) {
  ros::init(argc, argv, "navigator");
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  partial_map::NavigatorNode node(nh, pnh);
  node.run();
  node.finishIfRunning();
  if (node.finished() && node.shutdownWhenDone() && ros::ok()) {
    ros::WallDuration(1.0).sleep();  // let the latched final status go out
    ros::shutdown();
  } else if (ros::ok()) {
    ros::waitForShutdown();
  }
  return 0;
}
