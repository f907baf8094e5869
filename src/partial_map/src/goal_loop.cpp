#include "partial_map/goal_loop.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>

namespace partial_map {

namespace {
double dist(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }
constexpr double kInf = std::numeric_limits<double>::infinity();
// Lockstep: at most this many answers within one step (a frontier check may lead to a goal request,
// an early goal to a refresh); the rest waits for the next step.
constexpr int kMaxAnswersPerStep = 8;

std::string format(const char* f, ...) {
  char buf[512];
  va_list args;
  va_start(args, f);
  std::vsnprintf(buf, sizeof buf, f, args);
  va_end(args);
  return buf;
}
}  // namespace

GoalLoop::GoalLoop(const GoalLoopParams& params, const RunSummary& summary, Measure measure)
    : p_(params),
      measure_(std::move(measure)),
      summary_(summary),
      repeated_goals_(params.same_goal_radius, params.max_goal_repeats),
      watch_(params.same_goal_radius, params.preempt_confirmations, params.goal_frontier_slack),
      progress_(params.progress_timeout, params.progress_distance) {}

void GoalLoop::start(const GoalPose& start) {
  start_pose_ = start;
  started_ = true;
}

void GoalLoop::onLockstepStep(const LockstepView& view, unsigned timeouts) {
  view_ = view;
  lockstep_timeouts_ = timeouts;
  // A planner that is lost has no answer in the step (no count); one that answers with a smaller
  // count than before was restarted: its count starts again from the goals sent from now on.
  if (!view.has("goals_received")) return;
  const std::uint64_t received = view.max("goals_received");
  if (received < planner_received_) {
    planner_base_ = goals_sent_ >= received ? goals_sent_ - received : 0;
    planner_restarted_ = true;
  }
  planner_received_ = received;
}

LoopActions GoalLoop::take() {
  LoopActions out;
  out.swap(out_);
  return out;
}

void GoalLoop::emit(LoopAction::Type type, const std::string& text) {
  LoopAction a;
  a.type = type;
  a.text = text;
  out_.push_back(std::move(a));
}

// Lockstep: the planner takes a goal, the return goal included, in the order sent (lockstep_view.h).
void GoalLoop::emitGoal(const GoalPose& goal) {
  LoopAction a;
  a.type = LoopAction::kSendGoal;
  a.goal = goal;
  out_.push_back(std::move(a));
  ++goals_sent_;
}

RunMoment GoalLoop::measureNow() const {
  RunMoment m = measure_ ? measure_() : RunMoment{};
  m.sim_time_s = std::max(0.0, elapsed());
  return m;
}

void GoalLoop::sample(const std::string& state, const RunMoment* moment) {
  const RunMoment now = moment ? *moment : measureNow();
  record_.addSample({now.sim_time_s, now.distance_m, now.explored_pct, summary_.goals_selected, summary_.goals_failed});
  last_sample_ = now.sim_time_s;
  LoopAction a;
  a.type = LoopAction::kSample;
  a.status.state = state;
  a.status.strategy = summary_.strategy;
  a.status.explored_pct = now.explored_pct;
  a.status.distance_m = now.distance_m;
  a.status.goals_selected = summary_.goals_selected;
  a.status.goals_failed = summary_.goals_failed;
  a.status.layout_calls = summary_.layout_calls;
  a.status.fallbacks = summary_.fallbacks;
  a.status.termination = summary_.termination;
  out_.push_back(std::move(a));
}

bool GoalLoop::progressSampleDue(double t) const {
  const double now = end_elapsed_ >= 0.0 ? end_elapsed_ : t;
  return started_ && !finished_ && !returning_ && current_ && progress_.enabled() &&
         now - last_progress_check_ >= p_.sample_period;
}

bool GoalLoop::awaitsAnswer() const {
  return p_.lockstep && request_in_flight_ && !finished_ && !returning_ && !paused_ &&
         answers_in_step_ < kMaxAnswersPerStep;
}

LoopActions GoalLoop::tick(const TickInput& in) {
  clock_ = in.clock;
  if (!started_ || finished_) return take();
  if (returning_) {
    stepReturn(in);
    return take();
  }
  if (elapsed() - last_sample_ >= p_.sample_period) sample(paused_ ? "paused" : (current_ ? "exploring" : "computing_goal"));
  if (p_.time_limit > 0.0 && elapsed() >= p_.time_limit) {
    finish("time_limit");
    return take();
  }
  // A dead planner would leave goals pending forever: end the run as crashed instead.
  if (!in.planner.connected) {
    if (planner_lost_wall_ < 0) planner_lost_wall_ = clock_.wall;
    if (clock_.wall - planner_lost_wall_ > p_.planner_lost_timeout) {
      emit(LoopAction::kLogError, format("the move_base action server is gone for %.0f s", p_.planner_lost_timeout));
      finish("crashed");
      return take();
    }
  } else {
    planner_lost_wall_ = -1;
  }
  if (planner_restarted_) failGoalLostByPlanner();
  if (current_ && progress_.enabled() && elapsed() - last_progress_check_ >= p_.sample_period && in.progress)
    checkProgress(*in.progress);
  checkCurrentGoal(in.planner);
  if (p_.lockstep) {
    // Every request due at this step is made and answered before the step is (the node answers
    // while awaitsAnswer()): the clock cannot move meanwhile, so goals never depend on how long
    // they took to compute.
    // explore/resume is applied at a step, before its requests.
    answers_in_step_ = 0;
    if (updatePause() || paused_) return take();
    if (!request_in_flight_ && elapsed() >= retry_after_sim_) startNextRequest();
    return take();
  }
  if (request_in_flight_) {
    if (!in.answer) return take();
    request_in_flight_ = false;
    handleAnswer(*in.answer);
    if (finished_ || returning_ || request_in_flight_) return take();  // a frontier check may have asked again
  }
  if (updatePause() || paused_) return take();
  if (clock_.wall < retry_after_wall_) return take();
  startNextRequest();
  return take();
}

LoopActions GoalLoop::onAnswer(const LoopClock& clock, const GoalAnswer& answer) {
  clock_ = clock;
  if (!request_in_flight_ || finished_) return take();
  request_in_flight_ = false;
  if (p_.lockstep) ++answers_in_step_;
  handleAnswer(answer);
  if (p_.lockstep) continueLockstepRequests();
  return take();
}

void GoalLoop::continueLockstepRequests() {
  if (finished_ || returning_ || request_in_flight_ || answers_in_step_ >= kMaxAnswersPerStep) return;
  if (paused_ || elapsed() < retry_after_sim_) return;
  startNextRequest();
}

LoopActions GoalLoop::onRequestNotSent(const LoopClock& clock) {
  clock_ = clock;
  request_in_flight_ = false;
  // A frontier check preempted the goal and asked for the next one with the clock still paused.
  if (resume_if_not_sent_ && p_.sync) emit(LoopAction::kResumeSim);
  resume_if_not_sent_ = false;
  return take();
}

void GoalLoop::startNextRequest() {
  const bool idle = !current_ && !pending_;
  // While driving, keep one fresh goal in reserve (asynchronous request, thesis §5.3), or, with
  // precompute_next_goal off, only check that the current goal's frontier is still there.
  const bool refresh = current_ && elapsed() - std::max(last_response_sim_, goal_sent_sim_) >= p_.replan_period;
  // The goal's frontier was missing at the last look: look again at the next map rather than
  // after a whole replan_period, so confirming it is gone costs about one map update.
  const bool recheck = current_ && watch_.misses() > 0 && clock_.map_count != last_look_map_count_;
  if (idle) startRequest(false);
  else if (refresh || recheck) startRequest(!p_.precompute_next_goal);
}

void GoalLoop::startRequest(bool frontiers_only) {
  if (finished_ || returning_) return;  // the exploration is over: no request may pause the clock
  LoopAction a;
  a.type = LoopAction::kRequestGoal;
  a.frontiers_only = frontiers_only;
  a.pause_sim = p_.sync;  // doc/thesis_choices.md item 7: simulated time stands still while the goal is computed
  a.blacklist = blacklist_;
  out_.push_back(std::move(a));
  request_in_flight_ = true;
  resume_if_not_sent_ = false;
}

void GoalLoop::sendGoal(const GoalPose& goal, const std::optional<GoalChoice>& choice, double frontier_distance) {
  emitGoal(goal);
  current_ = goal;
  current_choice_ = choice;
  goal_sent_sim_ = elapsed();
  watch_.reset(frontier_distance);
  no_progress_ = false;
  progress_on_plan_ = false;
  progress_.start(goal_sent_sim_, kInf);
  ++summary_.goals_selected;
  emit(LoopAction::kLogInfo,
       format("goal %u -> (%.2f, %.2f)", summary_.goals_selected, goal.position.x, goal.position.y));
}

bool GoalLoop::isBlacklisted(const Point2& p) const {
  for (const auto& b : blacklist_)
    if (dist(b, p) < p_.same_goal_radius) return true;
  return false;
}

void GoalLoop::logGoalRequest(const GoalAnswer& a, const GoalChoice& choice, const std::string& action) {
  if (p_.decision_log) decisions_.add(goalRequestEntry(a, choice, action));
}

void GoalLoop::handleAnswer(const GoalAnswer& a) {
  looked_map_count_ = a.map_count;
  if (a.interrupted || !a.ok) ++summary_.next_goal_failures;
  if (a.ok && a.frontiers_only) {
    handleFrontierCheck(a);
    return;
  }
  if (p_.sync) emit(LoopAction::kResumeSim);
  if (!a.ok) {
    ++request_failures_;
    emit(LoopAction::kLogWarn, format("the next_goal call failed (%d in a row)", request_failures_));
    retry_after_wall_ = clock_.wall + 1.0;
    retry_after_sim_ = elapsed() + 1.0;
    if (request_failures_ >= p_.max_request_failures) finish("crashed");
    return;
  }
  request_failures_ = 0;
  // summary.json frontiers_dropped: the frontier rules' drops, summed over the goal requests.
  for (const auto& p : a.dropped_properties) ++summary_.frontiers_dropped[p.dropped_reason];
  if (a.layout_latency_s >= 0.0) {
    ++summary_.layout_calls;
    record_.addLayoutLatency(a.layout_latency_s);
  }
  if (a.fallback) {
    ++summary_.fallbacks;
    ++summary_.fallbacks_by_reason[fallbackReasonKey(a.fallback_reason)];  // summary.json fallbacks_by_reason
  }
  // Measured as layout_es's early stop is at termination, so a *with L* run shows when and where
  // ES (§4.4) would have ended it (summary.json layout_early_stop_first).
  if (a.layout_early_stop && !record_.layoutEarlyStopFirst()) {
    record_.addLayoutEarlyStop(measureNow());
    emit(LoopAction::kLogInfo, format("the layout's early-stop rule holds for the first time (%.1f s, %.1f %% explored)",
                                      record_.layoutEarlyStopFirst()->sim_time_s,
                                      record_.layoutEarlyStopFirst()->explored_pct));
  }
  last_response_sim_ = elapsed();
  if (a.status == AnswerStatus::kEarlyStop) {
    logGoalRequest(a, goalChoice(a, measureNow()), "finished");
    finish("early_stop");
    return;
  }
  if (a.status == AnswerStatus::kNoFrontiers) {
    if (current_) {
      // The map seen while driving has no frontier left: stop and ask once more from where we are.
      logGoalRequest(a, goalChoice(a, measureNow()), "preempted_current");
      preemptCurrentGoal();
      return;
    }
    logGoalRequest(a, goalChoice(a, measureNow()), "finished");
    finish("no_frontiers");
    return;
  }
  const GoalChoice choice = goalChoice(a, measureNow());
  const double frontier_distance = chosenFrontierDistance(a);
  if (paused_ || pause_requested_) {
    logGoalRequest(a, choice, "paused");  // asked before the pause: no goal is sent while paused
    return;
  }
  if (!current_) {
    logGoalRequest(a, choice, "sent");
    sendGoal(a.goal, choice, frontier_distance);
    return;
  }
  if (dist(a.goal.position, current_->position) < p_.same_goal_radius) {
    logGoalRequest(a, choice, "same_target");
    return;
  }
  if (p_.preempt_explored_goals && currentGoalFrontierGone(a.frontiers)) {
    emit(LoopAction::kLogInfo, "the current goal's frontier is explored; switching goal");
    logGoalRequest(a, choice, "preempted_current_and_sent");
    preemptCurrentGoal();
    sendGoal(a.goal, choice, frontier_distance);
    return;
  }
  logGoalRequest(a, choice, "pending");
  pending_ = a.goal;  // thesis §5.3: stored until the current goal is finished
  pending_choice_ = choice;
  pending_frontier_distance_ = frontier_distance;
}

// The answer to a frontiers-only request: when the current goal's frontier is gone (seen while
// driving) the goal is preempted and the next one is asked for at once, the clock still paused.
void GoalLoop::handleFrontierCheck(const GoalAnswer& a) {
  request_failures_ = 0;
  last_response_sim_ = elapsed();
  const bool none = a.status == AnswerStatus::kNoFrontiers;
  // With no frontier left anywhere the goal is gone too (after the same confirmations).
  const bool preempt = current_ && (p_.preempt_explored_goals || none) && currentGoalFrontierGone(a.frontiers);
  if (p_.decision_log && current_) {
    FrontierCheckEntry e;
    const RunMoment now = measureNow();
    e.sim_time_s = now.sim_time_s;
    e.explored_pct = now.explored_pct;
    e.frontiers = static_cast<int>(a.frontiers.size());
    const double d = distanceToFrontierCells(a.frontiers, current_->position);
    e.goal_to_frontier_m = std::isfinite(d) ? d : -1.0;
    e.action = preempt ? "preempted" : (watch_.misses() > 0 ? "missing" : "kept");
    decisions_.add(e);
  }
  if (preempt) {
    emit(LoopAction::kLogInfo, "the current goal's frontier is explored; choosing the next goal");
    preemptCurrentGoal();
    if (!pause_requested_) startRequest(false);
    if (request_in_flight_) {
      resume_if_not_sent_ = true;  // still paused; resumed when the goal arrives
      return;
    }
  }
  if (p_.sync) emit(LoopAction::kResumeSim);
}

// Cancels the current goal (recorded as preempted) and forgets the pending one.
void GoalLoop::preemptCurrentGoal() {
  emit(LoopAction::kCancelGoal);
  record_.addGoal({elapsed(), current_->position.x, current_->position.y, "preempted", "", current_choice_});
  current_.reset();
  pending_.reset();
}

// One look at the current goal's frontier (GoalFrontierWatch): true once it counts as gone.
// Every look counts: a check runs either after replan_period or on a new /map.
bool GoalLoop::currentGoalFrontierGone(const std::vector<AnswerFrontier>& frontiers) {
  last_look_map_count_ = looked_map_count_;
  return watch_.gone(++looks_, distanceToFrontierCells(frontiers, current_->position));
}

// Applies a pause / resume asked for on explore/resume; true when the state changed.
bool GoalLoop::updatePause() {
  if (pause_requested_ == paused_) return false;
  paused_ = pause_requested_;
  if (paused_) {
    if (current_) preemptCurrentGoal();
    pending_.reset();
    emit(LoopAction::kLogInfo, "paused (explore/resume false)");
  } else {
    emit(LoopAction::kLogInfo, "resumed");
  }
  sample(paused_ ? "paused" : "computing_goal");
  return true;
}

// progress_timeout: the distance still to drive is measured along the planner's newest path to
// this goal when there is one (its end near the goal, planned after the goal was sent), else the
// straight line.
void GoalLoop::checkProgress(const ProgressSample& s) {
  last_progress_check_ = elapsed();
  if (!s.robot) return;
  double remaining = -1.0;
  if (s.plan_after_goal && !s.plan.empty() && dist(s.plan.back(), current_->position) < 0.5)
    remaining = remainingAlongPath(s.plan, *s.robot);
  if (remaining >= 0.0 && !progress_on_plan_) {
    progress_on_plan_ = true;  // from the straight line to the path: a new baseline, not a stall
    progress_.start(elapsed(), remaining);
  }
  if (remaining < 0.0) remaining = dist(*s.robot, current_->position);
  if (progress_.stalled(elapsed(), remaining)) no_progress_ = true;
}

// Done = done at the planner: in lockstep its count for this step says so (lockstep_view.h), not
// the arrival time of the result.
bool GoalLoop::currentGoalDone(const PlannerStatus& planner) const {
  if (!p_.lockstep) return planner.done;
  return view_.goalFinished(plannerGoalNumber());
}

// The planner restarted (lockstep count) while a goal was out: the new planner never had it, so it
// fails with that reason, as an ABORTED goal would (free-running, actionlib reports it LOST). It is
// not blacklisted: nothing was learnt about the goal itself.
void GoalLoop::failGoalLostByPlanner() {
  planner_restarted_ = false;
  emit(LoopAction::kLogWarn, "move_base restarted");
  if (!current_) return;
  ++summary_.goals_failed;
  record_.addGoal({elapsed(), current_->position.x, current_->position.y, "failed",
                   "navigator: move_base restarted and lost the goal", current_choice_});
  emit(LoopAction::kLogWarn, format("goal (%.2f, %.2f) lost: move_base restarted", current_->position.x,
                                    current_->position.y));
  current_.reset();
  pending_.reset();
}

void GoalLoop::checkCurrentGoal(const PlannerStatus& planner) {
  if (!current_) return;
  const bool done = currentGoalDone(planner);
  const bool timed_out = p_.goal_timeout > 0.0 && elapsed() - goal_sent_sim_ > p_.goal_timeout;
  if (!done && !timed_out && !no_progress_) return;
  std::string outcome = "succeeded", reason;
  if (timed_out && !done) {
    emit(LoopAction::kCancelGoal);
    outcome = "failed";
    reason = "navigator: not reached within the goal timeout";
    emit(LoopAction::kLogWarn, format("goal not reached within %.0f s, counted as a failure", p_.goal_timeout));
  } else if (no_progress_ && !done) {
    emit(LoopAction::kCancelGoal);
    outcome = "failed";
    reason = "navigator: no progress towards the goal within the progress timeout";
    emit(LoopAction::kLogWarn, format("no progress towards goal (%.2f, %.2f) for %.0f s, counted as a failure",
                                      current_->position.x, current_->position.y, p_.progress_timeout));
  } else if (!planner.succeeded) {
    outcome = "failed";  // ABORTED (no path / no progress), REJECTED or LOST (doc/thesis_choices.md item 6)
    reason = planner.text;
    emit(LoopAction::kLogWarn, format("goal (%.2f, %.2f) failed: %s", current_->position.x, current_->position.y,
                                      planner.text.c_str()));
  }
  if (outcome == "failed") {
    ++summary_.goals_failed;
    blacklist_.push_back(current_->position);
  } else if (repeated_goals_.reached(current_->position)) {
    // Reached again and its frontier is still there: it cannot be explored from here.
    blacklist_.push_back(current_->position);
    ++summary_.goals_repeated;
    emit(LoopAction::kLogWarn, format("goal (%.2f, %.2f) reached again without its frontier going away; not chosen again",
                                      current_->position.x, current_->position.y));
  }
  record_.addGoal({elapsed(), current_->position.x, current_->position.y, outcome, reason, current_choice_});
  const Point2 finished = current_->position;
  current_.reset();
  if (pending_) {
    const GoalPose next = *pending_;
    pending_.reset();
    if (dist(next.position, finished) >= p_.same_goal_radius && !isBlacklisted(next.position))
      sendGoal(next, pending_choice_, pending_frontier_distance_);
  }
}

void GoalLoop::finish(const std::string& reason) {
  if (finished_ || returning_) return;
  end_elapsed_ = started_ ? std::max(0.0, elapsed()) : 0.0;
  if (request_in_flight_) emit(LoopAction::kDropRequest);
  request_in_flight_ = false;
  summary_.lockstep = p_.lockstep;
  summary_.scans_dropped = static_cast<long long>(view_.scansDropped());
  summary_.lockstep_timeouts = lockstep_timeouts_;
  if (p_.sync) emit(LoopAction::kResumeSim);
  if (current_) {
    emit(LoopAction::kCancelGoal);
    record_.addGoal({elapsed(), current_->position.x, current_->position.y, "preempted", "", current_choice_});
    current_.reset();
  }
  summary_.termination = reason;
  // The exploration's measurements end here; the drive back is not part of them.
  final_moment_ = measureNow();
  if (p_.return_to_start && start_pose_ && (reason == "no_frontiers" || reason == "early_stop")) {
    returning_ = true;
    emitGoal(*start_pose_);
    return_progress_ = GoalProgressMonitor(p_.progress_timeout > 0.0 ? p_.progress_timeout : 30.0, p_.progress_distance);
    return_progress_.start(clock_.t, kInf);
    emit(LoopAction::kLogInfo, format("%s; returning to the start (%.2f, %.2f)", reason.c_str(),
                                      start_pose_->position.x, start_pose_->position.y));
    LoopAction st;
    st.type = LoopAction::kStatus;
    st.status.state = "returning";
    st.status.strategy = summary_.strategy;
    st.status.explored_pct = final_moment_.explored_pct;
    out_.push_back(std::move(st));
    return;
  }
  finalize();
}

// return_to_start: drive back to the start pose after the exploration ended (explore_lite's
// return_to_init); the results are written once there (or when it cannot get there).
void GoalLoop::stepReturn(const TickInput& in) {
  const double now = clock_.t;
  const double remaining = in.robot ? dist(*in.robot, start_pose_->position) : -1.0;
  if (currentGoalDone(in.planner)) {
    finishReturn(in.planner.succeeded, in.robot);
    return;
  }
  const bool stalled = in.robot && return_progress_.stalled(now, remaining);
  if (stalled || now - end_elapsed_ > p_.return_timeout || !in.planner.connected) {
    emit(LoopAction::kCancelGoal);
    finishReturn(false, in.robot);
  }
}

void GoalLoop::finishReturn(bool reached, const std::optional<Point2>& robot) {
  if (!returning_) return;
  returning_ = false;
  ReturnToStart r;
  r.reached = reached;
  r.sim_time_s = clock_.t;
  if (robot) r.distance_m = dist(*robot, start_pose_->position);
  summary_.return_to_start = r;
  emit(LoopAction::kLogInfo,
       format("back at the start %s (%.2f m from it)", reached ? "(reached)" : "(not reached)", r.distance_m));
  finalize();
}

void GoalLoop::finalize() {
  finished_ = true;
  sample("finished", &final_moment_);
  summary_.sim_time_s = std::max(0.0, elapsed());
  summary_.distance_m = final_moment_.distance_m;
  summary_.explored_pct = final_moment_.explored_pct;
  emit(LoopAction::kLogInfo,
       format("finished (%s): %.1f s, %.1f m, %.1f %% explored, %u/%u goals failed, %u fallbacks",
              summary_.termination.c_str(), summary_.sim_time_s, summary_.distance_m, summary_.explored_pct,
              summary_.goals_failed, summary_.goals_selected, summary_.fallbacks));
  emit(LoopAction::kWriteResults);
}

LoopActions GoalLoop::shutdown(const LoopClock& clock, const std::optional<Point2>& robot) {
  clock_ = clock;
  if (returning_) finishReturn(false, robot);
  if (started_ && !finished_) finish("crashed");
  return take();
}

// The earliest step the loop needs next: its next sample, the time limit, the current goal's
// timeout and frontier check, a retry. A goal finishing needs no wish (the planner's control
// cycles are released anyway).
NextStep GoalLoop::nextStepNeeded() const {
  NextStep n;
  if (finished_) {
    n.never = true;
    return n;
  }
  if (!started_) {
    n.every = true;
    return n;
  }
  double next = last_sample_ + p_.sample_period;
  if (p_.time_limit > 0.0) next = std::min(next, p_.time_limit);
  if (current_) {
    if (p_.goal_timeout > 0.0) next = std::min(next, goal_sent_sim_ + p_.goal_timeout);  // 0 = no timeout
    next = std::min(next, std::max(last_response_sim_, goal_sent_sim_) + p_.replan_period);
  } else if (!pending_) {
    next = std::min(next, retry_after_sim_);  // idle: the next request
  }
  n.at = next;
  return n;
}

}  // namespace partial_map
