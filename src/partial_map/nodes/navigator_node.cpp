// navigator node (thesis §5.3 "Navigator"): the ROS side of the goal loop (goal_loop.h), which holds
// the goal life-cycle. This node turns topics, the move_base action and the exploration/next_goal
// service into the loop's events and carries out the actions it returns; the measurements of doc/interfaces.md, Measurements
// come from run_measurements.h. With ~lockstep (sync:=true, doc/interfaces.md) it is the last stage of the
// simulator's steps (stage_like_sim README "Lockstep"): everything happens at a step, after grid_slam
// and the planner have handled it, with the inputs they announced for it, so a run is the same on
// any load.
#include <atomic>
#include <memory>

#include <std_msgs/Bool.h>

#include "goal_request_client.h"
#include "lockstep_consumer.h"
#include "navigator_messages.h"
#include "navigator_params.h"
#include "navigator_prerequisites.h"
#include "planner_path_source.h"
#include "partial_map/goal_loop.h"
#include "partial_map/run_results.h"
#include "planner_client.h"
#include "robot_pose_source.h"
#include "ros_conversions.h"
#include "run_measurements.h"
#include "simulator_clock.h"
#include "wall_clock.h"

namespace partial_map {

class NavigatorNode {
 public:
  NavigatorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : nh_(nh),
        s_(loadNavigatorSettings(pnh)),
        poses_(s_.map_frame, s_.robot_frame, s_.loop.lockstep, s_.lockstep_input_timeout),
        planner_(s_.loop.lockstep, s_.lockstep_input_timeout),
        requests_(nh_, s_.next_goal_service, s_.next_goal_wait),
        sim_clock_(nh_),
        loop_(s_.loop, s_.identity, [this] { return measurements_.measure(); }),
        prerequisites_(s_, &measurements_, [this] { return planner_.connected(); }),
        appender_(s_.results_dir) {
    // explore_lite's controls: pause / resume, and the frontiers for rviz.
    resume_sub_ = nh_.subscribe("explore/resume", 10, &NavigatorNode::onResume, this);
    frontiers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("explore/frontiers", 1, true);
    map_sub_ = nh_.subscribe("map", 1, &RunMeasurements::onMap, &measurements_);
    if (s_.loop.progress_timeout > 0.0) plans_.subscribe(nh_, s_.plan_topic);
    gt_sub_ = nh_.subscribe("base_pose_ground_truth", 10, &RunMeasurements::onGroundTruthPose, &measurements_);
    status_pub_ = nh_.advertise<explore_msgs::ExplorationStatus>("/exploration/status", 10, true);
    if (s_.loop.lockstep) lockstep_ = std::make_unique<LockstepConsumer>(nh_, s_.lockstep_name);
  }

  // Free-running: a wall rate, since simulated time stops while paused in sync mode and runs many
  // times faster than real time otherwise, so a finished goal is noticed within a few simulated ms.
  void run() {
    if (lockstep_) return runLockstep();
    ros::WallRate rate(200.0);
    while (ros::ok() && !loop_.finished()) {
      step();
      rate.sleep();
    }
  }

  void finishIfRunning() { execute(loop_.shutdown(clock(), loop_.returning() ? poses_.position(step_time_) : std::nullopt)); }
  bool finished() const { return loop_.finished(); }
  bool shutdownWhenDone() const { return s_.shutdown_when_done; }

 private:
  // After the run it keeps answering, so a stack left running (launch required:=false) goes on.
  void runLockstep() {
    lockstep_->join(nh_, prerequisites_, map_sub_, gt_sub_);
    while (ros::ok() && !(loop_.finished() && s_.shutdown_when_done)) {
      const explore_msgs::LockstepStep::ConstPtr m = lockstep_->next();
      if (!m) continue;
      if (!loop_.finished()) handleLockstepStep(*m);
      const NextStep n = loop_.nextStepNeeded();
      std::optional<std::uint64_t> next;
      // 1 us early, so float rounding never skips the step the check would fire at.
      if (n.never) next = ~std::uint64_t{0};
      else if (!n.every) next = (start_time_ + ros::Duration(std::max(0.0, n.at - 1e-6))).toNSec();
      lockstep_->answer(*m, next);
    }
  }

  // What the simulator and grid_slam published with this step must be in before anything is measured.
  void handleLockstepStep(const explore_msgs::LockstepStep& m) {
    step_time_ = m.stamp;
    view_ = LockstepConsumer::viewOf(m);
    loop_.onLockstepStep(view_, m.timeouts);
    LockstepConsumer::awaitInputs(m, view_, measurements_, s_.lockstep_input_timeout);
    step();
  }

  void step() {
    if (!loop_.started() && !initialize()) return;
    loop_.onExploreResume(!pause_requested_);
    TickInput in;
    in.clock = clock();
    const bool counted = lockstep_ && loop_.awaitsGoalResult() && view_.goalFinished(loop_.plannerGoalNumber());
    in.planner = planner_.status(counted ? loop_.plannerGoalNumber() : 0);
    if (loop_.progressSampleDue(in.clock.t)) in.progress = plans_.sample(poses_.position(step_time_), sent_stamp_);
    if (loop_.returning()) in.robot = poses_.position(step_time_);
    if (!lockstep_ && loop_.requestInFlight() && requests_.ready()) in.answer = takeAnswer();
    execute(loop_.tick(in));
    // Lockstep: every request due at this step is answered within it (the clock cannot move meanwhile).
    while (loop_.awaitsAnswer() && requests_.valid()) {
      const GoalAnswer a = takeAnswer();
      execute(loop_.onAnswer(clock(), a));
    }
  }

  bool initialize() {
    if (!measurements_.map()) {
      ROS_INFO_THROTTLE(5.0, "navigator: waiting for /map");
      return false;
    }
    geometry_msgs::PoseStamped pose;
    if (!poses_.pose(step_time_, &pose) || !prerequisites_.ready()) return false;
    start_time_ = simNow();
    start_wall_ = wallNow();
    loop_.start(toGoalPose(pose.pose, pose.header.frame_id));  // where return_to_start drives back to
    ROS_INFO("navigator: exploring with strategy %s (sync %s%s, time limit %.0f s)", s_.identity.strategy.c_str(),
             s_.loop.sync ? "on" : "off", lockstep_ ? ", lockstep" : "", s_.loop.time_limit);
    return true;
  }

  void execute(const LoopActions& actions) {
    for (const LoopAction& a : actions) {
      switch (a.type) {
        case LoopAction::kSendGoal:
          sent_stamp_ = simNow();
          planner_.send(a.goal, sent_stamp_);
          break;
        case LoopAction::kCancelGoal: planner_.cancel(); break;
        case LoopAction::kRequestGoal:
          if (!startRequest(a)) execute(loop_.onRequestNotSent(clock()));
          break;
        case LoopAction::kResumeSim: sim_clock_.resume(); break;
        case LoopAction::kDropRequest: requests_.waitFor(5.0); break;
        case LoopAction::kSample:
          measurements_.sampleLocalization(poses_.buffer(), s_.map_frame, s_.robot_frame,
                                           lockstep_ ? s_.lockstep_input_timeout : 0.0);
          appendRows();  // on disk before the status that reports them goes out
          status_pub_.publish(toStatusMsg(a.status, simNow()));
          break;
        case LoopAction::kStatus: status_pub_.publish(toStatusMsg(a.status, simNow())); break;
        case LoopAction::kWriteResults: writeResults(); break;
        case LoopAction::kLogInfo: ROS_INFO("navigator: %s", a.text.c_str()); break;
        case LoopAction::kLogWarn: ROS_WARN("navigator: %s", a.text.c_str()); break;
        case LoopAction::kLogError: ROS_ERROR("navigator: %s", a.text.c_str()); break;
      }
    }
    appendRows();
  }

  void appendRows() {
    if (loop_.started() && !appender_.append(loop_.record()))
      ROS_ERROR_ONCE("navigator: could not append to the result files in %s", s_.results_dir.c_str());
  }

  bool startRequest(const LoopAction& a) {
    explore_msgs::GetNextGoal srv;
    srv.request.frontiers_only = a.frontiers_only;
    srv.request.map = *measurements_.map();
    const unsigned long map_count = measurements_.mapCount();
    if (!poses_.pose(step_time_, &srv.request.robot_pose)) return false;
    for (const Point2& b : a.blacklist) srv.request.blacklist.push_back(toPointMsg(b));
    srv.request.strategy = s_.identity.strategy;
    if (a.pause_sim) sim_clock_.pause();  // doc/thesis_choices.md item 7: simulated time stands still meanwhile
    requests_.start(srv, map_count);
    return true;
  }

  // The answer in, with its frontiers shown on explore/frontiers.
  GoalAnswer takeAnswer() {
    explore_msgs::GetNextGoal::Response res;
    GoalAnswer a = requests_.take(&res);
    if (a.ok) frontiers_pub_.publish(frontierMarkers(res, s_.map_frame, simNow()));
    return a;
  }

  void writeResults() {
    RunSummary summary = loop_.summary();
    summary.wall_time_s = wallNow() - start_wall_;
    summary.localization = measurements_.localization();
    summary.map_alignment = measurements_.mapAlignment(s_.map_alignment_service);
    if (summary.map_alignment)
      ROS_INFO("navigator: %zu occupied map cells, %.1f %% within one cell of a true wall",
               summary.map_alignment->occupied_cells, 100.0 * summary.map_alignment->within_1_cell);
    if (s_.results_dir.empty()) return;
    appender_.written(loop_.record());
    if (writeRunResults(s_.results_dir, summary, loop_.record(), s_.loop.decision_log ? &loop_.decisions() : nullptr))
      ROS_INFO("navigator: results written to %s", s_.results_dir.c_str());
    else
      ROS_ERROR("navigator: could not write the results to %s", s_.results_dir.c_str());
  }

  // explore/resume (std_msgs/Bool): false pauses (the goal is cancelled, no goal is sent), true resumes.
  void onResume(const std_msgs::Bool::ConstPtr& msg) { pause_requested_ = !msg->data; }

  // Simulated time: the step being handled in lockstep (ros::Time::now() equals it, but the step is
  // what the run is measured in).
  ros::Time simNow() const { return lockstep_ ? step_time_ : ros::Time::now(); }
  LoopClock clock() const { return {(simNow() - start_time_).toSec(), wallNow(), measurements_.mapCount()}; }

  ros::NodeHandle nh_;
  NavigatorSettings s_;
  RobotPoseSource poses_;
  PlannerClient planner_;
  PlannerPathSource plans_;
  GoalRequestClient requests_;
  SimulatorClock sim_clock_;
  RunMeasurements measurements_;
  GoalLoop loop_;
  NavigatorPrerequisites prerequisites_;
  RunResultsAppender appender_;
  std::unique_ptr<LockstepConsumer> lockstep_;
  LockstepView view_;
  ros::Subscriber map_sub_, gt_sub_, resume_sub_;
  ros::Publisher status_pub_, frontiers_pub_;
  std::atomic<bool> pause_requested_{false};
  ros::Time start_time_, step_time_, sent_stamp_;
  double start_wall_ = 0.0;
};

}  // namespace partial_map

int main(int argc, char** argv) {
  ros::init(argc, argv, "navigator");
  ros::NodeHandle nh, pnh("~");
  if (!partial_map::runArgumentsUsable(pnh)) return 2;  // the navigator is required: the launch ends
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
