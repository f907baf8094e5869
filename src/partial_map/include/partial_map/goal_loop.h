// The navigator's goal life-cycle (thesis §5.3 "Navigator"), free of ROS: it asks for goals while the
// robot drives (asynchronous requests), sends them to the planner, stores a goal that arrives early
// until the current one is finished, counts failed goals and blacklists them (doc/thesis_choices.md item 6), drops a
// goal whose frontier is gone (goal_monitor.h) or that the robot stopped getting closer to, and ends
// the run on NO_FRONTIERS / EARLY_STOP (§4.4) / the time limit, optionally after driving back to the
// start. It records the measurements of doc/interfaces.md, Measurements (exploration_metrics.h) and decisions.jsonl
// (decision_log.h). In sync mode (doc/thesis_choices.md item 7) the clock stands still while a goal is computed;
// in lockstep (doc/interfaces.md; stage_like_sim README "Lockstep") a goal is finished when the planner's own
// count says so (lockstep_view.h), and every request due at a step is answered within it.
//
// The node feeds it events (tick, answers, lockstep steps, explore/resume) and carries out the
// actions it returns, in order (goal_loop_io.h).
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "partial_map/decision_log.h"
#include "partial_map/exploration_metrics.h"
#include "partial_map/goal_loop_io.h"
#include "partial_map/goal_monitor.h"
#include "partial_map/lockstep_view.h"
#include "partial_map/repeated_goal_detector.h"

namespace partial_map {

struct GoalLoopParams {
  bool sync = false;       // doc/thesis_choices.md item 7: the simulator is paused during each goal request
  bool lockstep = false;   // doc/interfaces.md
  double time_limit = 0.0;       // simulated s; 0 = none
  double sample_period = 1.0;    // simulated s between timeseries samples
  double replan_period = 5.0;    // simulated s between requests while driving
  // While driving, keep one fresh goal in reserve; false: only check the goal's frontier.
  bool precompute_next_goal = true;
  double goal_timeout = 0.0;     // simulated s per goal; 0 = none
  double progress_timeout = 30.0, progress_distance = 0.5;  // GoalProgressMonitor; timeout 0 = off
  double same_goal_radius = 0.5;  // m: goals this close are the same (pending, blacklist, repeats)
  int preempt_confirmations = 2;  // GoalFrontierWatch
  double goal_frontier_slack = 0.1;
  int max_goal_repeats = 2;       // RepeatedGoalDetector
  bool preempt_explored_goals = true;
  int max_request_failures = 20;  // failed next_goal calls in a row that end the run as crashed
  double planner_lost_timeout = 10.0;  // wall s without the planner's action server: crashed
  bool decision_log = true;
  bool return_to_start = false;   // explore_lite's return_to_init
  double return_timeout = 600.0;  // simulated s for the drive back
};

// The earliest lockstep step the loop needs next (simulated s since the start).
struct NextStep {
  bool every = false;  // not started: every step
  bool never = false;  // finished
  double at = 0.0;
};

class GoalLoop {
 public:
  // Distance driven and explored % now; the loop sets the moment's simulated time itself.
  using Measure = std::function<RunMoment()>;

  // `summary`: the run's identity (world, strategy, alpha, seed); the loop fills in the rest.
  GoalLoop(const GoalLoopParams& params, const RunSummary& summary, Measure measure);

  // The run starts now (elapsed 0) at `start` (map frame), where ~return_to_start drives back to.
  void start(const GoalPose& start);
  // What grid_slam and the planner announced for the current lockstep step, and the watchdog count.
  void onLockstepStep(const LockstepView& view, unsigned timeouts);
  // explore/resume: false pauses (the goal is cancelled, none is sent), true resumes.
  void onExploreResume(bool resume) { pause_requested_ = !resume; }

  // Whether the next tick at `t` checks the progress towards the goal (then give it a sample).
  bool progressSampleDue(double t) const;
  LoopActions tick(const TickInput& in);
  // The answer to the request in flight.
  LoopActions onAnswer(const LoopClock& clock, const GoalAnswer& answer);
  // The node could not make the request asked for (no robot pose yet).
  LoopActions onRequestNotSent(const LoopClock& clock);
  // Lockstep: the request in flight is to be answered within this step (not while paused).
  bool awaitsAnswer() const;
  // The node is shutting down (Ctrl-C, a required node died): an unfinished run is "crashed"; one
  // driving back to the start writes its results as they are. `robot`: where it is (map frame).
  LoopActions shutdown(const LoopClock& clock, const std::optional<Point2>& robot);

  NextStep nextStepNeeded() const;
  bool started() const { return started_; }
  bool finished() const { return finished_; }
  bool returning() const { return returning_; }
  bool requestInFlight() const { return request_in_flight_; }
  // A goal is out at the planner whose end the node should wait for (lockstep: once counted).
  bool awaitsGoalResult() const { return current_ || returning_; }
  std::uint64_t goalsSent() const { return goals_sent_; }
  // Lockstep: the current goal's number in the running planner's own count (goals sent to an
  // earlier, restarted planner do not count there).
  std::uint64_t plannerGoalNumber() const { return goals_sent_ - planner_base_; }
  // Simulated s since the start; frozen when the run ends.
  double elapsed() const { return end_elapsed_ >= 0.0 ? end_elapsed_ : clock_.t; }

  const RunSummary& summary() const { return summary_; }
  const ExplorationRecord& record() const { return record_; }
  const DecisionLog& decisions() const { return decisions_; }
  const std::vector<Point2>& blacklist() const { return blacklist_; }
  const std::optional<GoalPose>& currentGoal() const { return current_; }
  const std::optional<GoalPose>& pendingGoal() const { return pending_; }
  bool paused() const { return paused_; }

 private:
  void handleAnswer(const GoalAnswer& a);
  void handleFrontierCheck(const GoalAnswer& a);
  void continueLockstepRequests();
  void startNextRequest();
  void startRequest(bool frontiers_only);
  void sendGoal(const GoalPose& goal, const std::optional<GoalChoice>& choice, double frontier_distance);
  void checkProgress(const ProgressSample& s);
  void checkCurrentGoal(const PlannerStatus& planner);
  void failGoalLostByPlanner();
  bool currentGoalDone(const PlannerStatus& planner) const;
  void preemptCurrentGoal();
  bool currentGoalFrontierGone(const std::vector<AnswerFrontier>& frontiers);
  bool updatePause();
  bool isBlacklisted(const Point2& p) const;
  void stepReturn(const TickInput& in);
  void finish(const std::string& reason);
  void finishReturn(bool reached, const std::optional<Point2>& robot);
  void finalize();
  RunMoment measureNow() const;
  void sample(const std::string& state, const RunMoment* moment = nullptr);
  void logGoalRequest(const GoalAnswer& a, const GoalChoice& choice, const std::string& action);
  void emit(LoopAction::Type type, const std::string& text = "");
  void emitGoal(const GoalPose& goal);
  LoopActions take();

  GoalLoopParams p_;
  Measure measure_;
  LoopClock clock_;
  LoopActions out_;

  RunSummary summary_;
  ExplorationRecord record_;
  DecisionLog decisions_;
  std::vector<Point2> blacklist_;
  RepeatedGoalDetector repeated_goals_;
  GoalFrontierWatch watch_;
  GoalProgressMonitor progress_, return_progress_;
  LockstepView view_;
  unsigned lockstep_timeouts_ = 0;

  bool started_ = false, finished_ = false, returning_ = false;
  bool paused_ = false, pause_requested_ = false;
  bool request_in_flight_ = false, resume_if_not_sent_ = false;
  int answers_in_step_ = 0;  // lockstep: answers handled within the current step
  std::optional<GoalPose> current_, pending_, start_pose_;
  std::optional<GoalChoice> current_choice_, pending_choice_;
  double pending_frontier_distance_ = -1.0;
  std::uint64_t goals_sent_ = 0;
  // Lockstep: goals sent before the running planner started, and its last announced goal count;
  // a count that goes down is a restarted planner (explore.launch respawns it).
  std::uint64_t planner_base_ = 0, planner_received_ = 0;
  bool planner_restarted_ = false;
  int request_failures_ = 0;
  unsigned long looks_ = 0, looked_map_count_ = 0, last_look_map_count_ = 0;
  bool no_progress_ = false, progress_on_plan_ = false;
  double last_sample_ = -1e9, last_progress_check_ = -1e9;
  double end_elapsed_ = -1.0, last_response_sim_ = 0.0, goal_sent_sim_ = 0.0;
  double retry_after_wall_ = 0.0, retry_after_sim_ = 0.0, planner_lost_wall_ = -1.0;
  RunMoment final_moment_;
};

}  // namespace partial_map
