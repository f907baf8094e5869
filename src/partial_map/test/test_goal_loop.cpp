// The navigator's goal life-cycle (goal_loop.h, thesis §5.3) driven by hand-made events: arrival,
// failure and blacklist, the pending goal, preemption when the goal's frontier is gone (after its
// confirmations), the goal and progress timeouts, early stop and no frontiers, sync pauses, the
// explore/resume pause, return to start, lockstep (goal finished by the planner's count, requests
// answered within the step), the time limit and the fallbacks counted by reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <string>

#include "partial_map/goal_loop.h"

using namespace partial_map;

namespace {

GoalPose pose(double x, double y) {
  GoalPose g;
  g.position = {x, y};
  g.frame_id = "map";
  return g;
}

// A goal answer at (x, y) chosen for a frontier whose cells lie `frontier_offset` m beyond it in x.
GoalAnswer goalAt(double x, double y, unsigned long map_count = 1, double frontier_offset = 0.3) {
  GoalAnswer a;
  a.ok = true;
  a.map_count = map_count;
  a.map_resolution = 0.1f;
  a.status = AnswerStatus::kGoal;
  a.goal = pose(x, y);
  a.chosen_frontier_id = 3;
  AnswerFrontier f;
  f.id = 3;
  f.cells = {{x + frontier_offset, y}, {x + frontier_offset, y + 0.1}};
  f.candidate = {x + frontier_offset, y};
  a.frontiers.push_back(f);
  return a;
}

GoalAnswer statusOnly(AnswerStatus s) {
  GoalAnswer a;
  a.ok = true;
  a.status = s;
  return a;
}

// A frontiers-only answer whose one frontier lies at (fx, fy).
GoalAnswer frontierCheck(double fx, double fy, unsigned long map_count) {
  GoalAnswer a;
  a.ok = true;
  a.frontiers_only = true;
  a.map_count = map_count;
  AnswerFrontier f;
  f.id = 1;
  f.cells = {{fx, fy}};
  a.frontiers.push_back(f);
  return a;
}

std::size_t count(const LoopActions& as, LoopAction::Type t) {
  return static_cast<std::size_t>(std::count_if(as.begin(), as.end(), [&](const LoopAction& a) { return a.type == t; }));
}
const LoopAction* find(const LoopActions& as, LoopAction::Type t) {
  for (const auto& a : as)
    if (a.type == t) return &a;
  return nullptr;
}
const LoopAction* findLast(const LoopActions& as, LoopAction::Type t) {
  for (auto it = as.rbegin(); it != as.rend(); ++it)
    if (it->type == t) return &*it;
  return nullptr;
}
std::size_t indexOf(const LoopActions& as, LoopAction::Type t) {
  for (std::size_t k = 0; k < as.size(); ++k)
    if (as[k].type == t) return k;
  return as.size();
}

struct Harness {
  GoalLoopParams params;
  RunMoment moment{0.0, 3.0, 40.0};
  std::unique_ptr<GoalLoop> loop;
  LoopClock clock;
  PlannerStatus planner;

  explicit Harness(GoalLoopParams p = GoalLoopParams()) : params(p) {
    RunSummary s;
    s.strategy = "nbv";
    loop = std::make_unique<GoalLoop>(params, s, [this] { return moment; });
    loop->start(pose(0.0, 0.0));
  }
  LoopActions tick(double t, std::optional<GoalAnswer> answer = std::nullopt,
                   std::optional<ProgressSample> progress = std::nullopt, std::optional<Point2> robot = std::nullopt) {
    clock.t = t;
    clock.wall = t;
    TickInput in;
    in.clock = clock;
    in.planner = planner;
    in.answer = std::move(answer);
    in.progress = std::move(progress);
    in.robot = robot;
    return loop->tick(in);
  }
  LoopActions answer(const GoalAnswer& a) { return loop->onAnswer(clock, a); }
  // Idle -> request -> goal (x, y) sent; the planner then works on it.
  void driveTo(double t, double x, double y) {
    LoopActions as = tick(t);
    ASSERT_NE(find(as, LoopAction::kRequestGoal), nullptr);
    as = tick(t, goalAt(x, y));
    ASSERT_NE(find(as, LoopAction::kSendGoal), nullptr);
    planner = PlannerStatus();
  }
  // A new map (`map_count`) and a frontier check due at `t`: its request, then its answer with one
  // frontier cell at `frontier`.
  LoopActions frontierCheckAt(double t, unsigned long map_count, const Point2& frontier) {
    clock.map_count = map_count;
    EXPECT_NE(find(tick(t), LoopAction::kRequestGoal), nullptr);
    return tick(t, frontierCheck(frontier.x, frontier.y, map_count));
  }
  void plannerEnds(bool succeeded, const std::string& text = "") {
    planner.done = true;
    planner.succeeded = succeeded;
    planner.text = text;
  }
};

GoalLoopParams freeRunning() {
  GoalLoopParams p;
  p.progress_timeout = 0.0;
  p.decision_log = true;
  return p;
}

}  // namespace

TEST(GoalLoop, IdleLoopAsksForAGoalAndSendsTheAnswer) {
  Harness h(freeRunning());
  LoopActions as = h.tick(0.0);
  ASSERT_EQ(count(as, LoopAction::kRequestGoal), 1u);
  EXPECT_FALSE(find(as, LoopAction::kRequestGoal)->frontiers_only);
  EXPECT_EQ(count(as, LoopAction::kSample), 1u);  // the first sample at t = 0
  EXPECT_EQ(find(as, LoopAction::kSample)->status.state, "computing_goal");
  EXPECT_TRUE(h.loop->requestInFlight());
  as = h.tick(0.1);  // the answer is not in yet: nothing new is asked
  EXPECT_EQ(count(as, LoopAction::kRequestGoal), 0u);
  as = h.tick(0.2, goalAt(2.0, 1.0));
  const LoopAction* send = find(as, LoopAction::kSendGoal);
  ASSERT_NE(send, nullptr);
  EXPECT_DOUBLE_EQ(send->goal.position.x, 2.0);
  EXPECT_EQ(h.loop->summary().goals_selected, 1u);
  EXPECT_EQ(h.loop->goalsSent(), 1u);
  ASSERT_EQ(h.loop->decisions().lines().size(), 1u);
  EXPECT_NE(h.loop->decisions().lines()[0].find("\"sent\""), std::string::npos);
}

TEST(GoalLoop, ArrivalIsRecordedAndTheNextGoalAskedFor) {
  Harness h(freeRunning());
  h.driveTo(0.0, 2.0, 1.0);
  h.tick(0.5);
  EXPECT_TRUE(h.loop->currentGoal().has_value());
  h.plannerEnds(true);
  LoopActions as = h.tick(4.0);
  ASSERT_EQ(h.loop->record().goals().size(), 1u);
  EXPECT_EQ(h.loop->record().goals()[0].outcome, "succeeded");
  EXPECT_DOUBLE_EQ(h.loop->record().goals()[0].sim_time_s, 4.0);
  EXPECT_FALSE(h.loop->currentGoal().has_value());
  EXPECT_TRUE(h.loop->blacklist().empty());
  EXPECT_EQ(count(as, LoopAction::kRequestGoal), 1u);  // idle again
}

TEST(GoalLoop, FailedGoalIsCountedAndBlacklisted) {
  Harness h(freeRunning());
  h.driveTo(0.0, 2.0, 1.0);
  h.plannerEnds(false, "ABORTED: no path");
  LoopActions as = h.tick(3.0);
  EXPECT_EQ(h.loop->summary().goals_failed, 1u);
  ASSERT_EQ(h.loop->record().goals().size(), 1u);
  EXPECT_EQ(h.loop->record().goals()[0].outcome, "failed");
  EXPECT_EQ(h.loop->record().goals()[0].reason, "ABORTED: no path");
  ASSERT_EQ(h.loop->blacklist().size(), 1u);
  const LoopAction* req = find(as, LoopAction::kRequestGoal);
  ASSERT_NE(req, nullptr);  // the next request carries the blacklist (doc/thesis_choices.md item 6)
  ASSERT_EQ(req->blacklist.size(), 1u);
  EXPECT_DOUBLE_EQ(req->blacklist[0].x, 2.0);
}

TEST(GoalLoop, PendingGoalWaitsForTheCurrentOneAndIsDroppedWhenBlacklisted) {
  GoalLoopParams p = freeRunning();
  p.replan_period = 5.0;
  Harness h(p);
  h.driveTo(0.0, 2.0, 1.0);
  LoopActions as = h.tick(5.0);  // replan period over: a refresh request while driving
  ASSERT_NE(find(as, LoopAction::kRequestGoal), nullptr);
  as = h.tick(5.1, goalAt(6.0, 1.0));
  EXPECT_EQ(count(as, LoopAction::kSendGoal), 0u);  // thesis §5.3: stored until the current one ends
  ASSERT_TRUE(h.loop->pendingGoal().has_value());
  h.plannerEnds(true);
  as = h.tick(7.0);
  const LoopAction* send = find(as, LoopAction::kSendGoal);
  ASSERT_NE(send, nullptr);
  EXPECT_DOUBLE_EQ(send->goal.position.x, 6.0);

  // A pending goal next to an earlier failed (blacklisted) goal is not sent when the current one ends.
  Harness f(p);
  f.driveTo(0.0, 2.0, 1.0);
  f.plannerEnds(false, "ABORTED: blocked");
  as = f.tick(1.0);  // goal A failed and blacklisted; idle: a new request
  ASSERT_NE(find(as, LoopAction::kRequestGoal), nullptr);
  f.planner = PlannerStatus();
  ASSERT_NE(find(f.tick(1.1, goalAt(6.0, 1.0)), LoopAction::kSendGoal), nullptr);  // goal B
  ASSERT_NE(find(f.tick(6.2), LoopAction::kRequestGoal), nullptr);
  f.tick(6.3, goalAt(2.2, 1.0));  // C, 0.2 m from A
  ASSERT_TRUE(f.loop->pendingGoal().has_value());
  f.plannerEnds(true);
  as = f.tick(8.0);
  EXPECT_EQ(count(as, LoopAction::kSendGoal), 0u);
  EXPECT_FALSE(f.loop->pendingGoal().has_value());
}

TEST(GoalLoop, GoalWhoseFrontierIsGoneIsPreemptedAfterTheConfirmations) {
  GoalLoopParams p = freeRunning();
  p.sync = true;
  p.precompute_next_goal = false;  // sync: the periodic request is a frontier check
  p.preempt_confirmations = 2;
  p.replan_period = 5.0;
  Harness h(p);
  h.driveTo(0.0, 2.0, 1.0);
  h.clock.map_count = 2;
  LoopActions as = h.tick(5.0);
  const LoopAction* req = find(as, LoopAction::kRequestGoal);
  ASSERT_NE(req, nullptr);
  EXPECT_TRUE(req->frontiers_only);
  EXPECT_TRUE(req->pause_sim);
  // The frontier is still next to the goal: kept, and the clock resumed.
  as = h.tick(5.0, frontierCheck(2.3, 1.0, 2));
  EXPECT_TRUE(h.loop->currentGoal().has_value());
  EXPECT_EQ(count(as, LoopAction::kResumeSim), 1u);
  // Gone at one look (map 3): only missing; looked at again at the next map, not after 5 s.
  as = h.frontierCheckAt(10.0, 3, {8.0, 8.0});
  EXPECT_TRUE(h.loop->currentGoal().has_value());
  EXPECT_EQ(count(as, LoopAction::kCancelGoal), 0u);
  as = h.tick(10.5);  // same map: no new look
  EXPECT_EQ(count(as, LoopAction::kRequestGoal), 0u);
  // Gone at the second distinct map: preempted, and the next goal asked for with the clock still paused.
  as = h.frontierCheckAt(10.6, 4, {8.0, 8.0});
  EXPECT_FALSE(h.loop->currentGoal().has_value());
  EXPECT_EQ(count(as, LoopAction::kCancelGoal), 1u);
  req = find(as, LoopAction::kRequestGoal);
  ASSERT_NE(req, nullptr);
  EXPECT_FALSE(req->frontiers_only);
  EXPECT_EQ(count(as, LoopAction::kResumeSim), 0u);
  ASSERT_EQ(h.loop->record().goals().size(), 1u);
  EXPECT_EQ(h.loop->record().goals()[0].outcome, "preempted");
  // No robot pose for that request: the clock is resumed rather than left paused.
  as = h.loop->onRequestNotSent(h.clock);
  EXPECT_EQ(count(as, LoopAction::kResumeSim), 1u);
  EXPECT_FALSE(h.loop->requestInFlight());
}

TEST(GoalLoop, NewGoalPreemptsTheCurrentOneWhoseFrontierIsGone) {
  GoalLoopParams p = freeRunning();
  p.preempt_confirmations = 1;
  Harness h(p);
  h.driveTo(0.0, 2.0, 1.0);
  h.tick(5.0);
  // The fresh goal's answer has no frontier near the current goal any more.
  GoalAnswer next = goalAt(6.0, 1.0, 2);
  LoopActions as = h.tick(5.1, next);
  EXPECT_LT(indexOf(as, LoopAction::kCancelGoal), indexOf(as, LoopAction::kSendGoal));
  ASSERT_TRUE(h.loop->currentGoal().has_value());
  EXPECT_DOUBLE_EQ(h.loop->currentGoal()->position.x, 6.0);
}

TEST(GoalLoop, GoalTimeoutCancelsAndFailsTheGoal) {
  GoalLoopParams p = freeRunning();
  p.goal_timeout = 30.0;
  p.replan_period = 1000.0;
  Harness h(p);
  h.driveTo(0.0, 2.0, 1.0);
  LoopActions as = h.tick(30.0);
  EXPECT_EQ(count(as, LoopAction::kCancelGoal), 0u);  // not over the timeout yet
  as = h.tick(30.2);
  EXPECT_EQ(count(as, LoopAction::kCancelGoal), 1u);
  ASSERT_EQ(h.loop->record().goals().size(), 1u);
  EXPECT_EQ(h.loop->record().goals()[0].outcome, "failed");
  EXPECT_EQ(h.loop->record().goals()[0].reason, "navigator: not reached within the goal timeout");
  EXPECT_EQ(h.loop->blacklist().size(), 1u);
}

TEST(GoalLoop, ProgressTimeoutFailsAGoalTheRobotStoppedGettingCloserTo) {
  GoalLoopParams p = freeRunning();
  p.progress_timeout = 10.0;
  p.progress_distance = 0.5;
  p.sample_period = 1.0;
  p.replan_period = 1000.0;
  Harness h(p);
  h.driveTo(0.0, 10.0, 0.0);
  ProgressSample s;
  // Getting closer along the planner's path for a while: no failure.
  for (int k = 1; k <= 8; ++k) {
    EXPECT_TRUE(h.loop->progressSampleDue(k));
    s.robot = Point2{static_cast<double>(k), 0.0};
    s.plan = {{static_cast<double>(k), 0.0}, {10.0, 0.0}};
    s.plan_after_goal = true;
    h.tick(k, std::nullopt, s);
  }
  EXPECT_TRUE(h.loop->currentGoal().has_value());
  EXPECT_FALSE(h.loop->progressSampleDue(8.5));  // checked once per sample period
  // Then stuck at x = 8 for more than the timeout.
  LoopActions as;
  for (int k = 9; k <= 19 && h.loop->currentGoal(); ++k) as = h.tick(k, std::nullopt, s);
  EXPECT_FALSE(h.loop->currentGoal().has_value());
  EXPECT_EQ(count(as, LoopAction::kCancelGoal), 1u);
  ASSERT_EQ(h.loop->record().goals().size(), 1u);
  EXPECT_EQ(h.loop->record().goals()[0].reason, "navigator: no progress towards the goal within the progress timeout");
  EXPECT_GE(h.loop->record().goals()[0].sim_time_s, 18.0);
}

// summary.json fallbacks_by_reason: every fallback answer counted under its reason's key, adding up to
// `fallbacks`; answers that did not fall back count under none.
TEST(GoalLoop, FallbacksAreCountedByReason) {
  Harness h(freeRunning());
  auto called = [](GoalAnswer a) {
    a.layout_latency_s = 0.1;
    return a;
  };
  auto fellBack = [&](GoalAnswer a, const std::string& reason) {
    a.fallback = true;
    a.fallback_reason = reason;
    return called(a);
  };
  const std::string timeout = "layout service failed: no answer from /map_analyzer/predict_layout within 5.000000 s";
  h.driveTo(0.0, 1.0, 0.0);
  const std::vector<GoalAnswer> answers = {
      fellBack(goalAt(2.0, 0.0), timeout), fellBack(goalAt(3.0, 0.0), "no reachable frontier tied to a partial room"),
      called(goalAt(4.0, 0.0)), fellBack(goalAt(5.0, 0.0), timeout)};
  double t = 1.0;
  for (const GoalAnswer& a : answers) {
    h.plannerEnds(true);
    ASSERT_NE(find(h.tick(t), LoopAction::kRequestGoal), nullptr);
    ASSERT_NE(find(h.tick(t + 0.1, a), LoopAction::kSendGoal), nullptr);
    h.planner = PlannerStatus();
    t += 1.0;
  }
  const RunSummary& s = h.loop->summary();
  EXPECT_EQ(s.fallbacks, 3u);
  EXPECT_EQ(s.layout_calls, 4u);
  const std::map<std::string, unsigned> expected = {{"layout_timeout", 2u}, {"no_partial_room", 1u}};
  EXPECT_EQ(s.fallbacks_by_reason, expected);
}

TEST(GoalLoop, EarlyStopEndsTheRunAndWritesTheResults) {
  Harness h(freeRunning());
  h.driveTo(0.0, 2.0, 1.0);
  h.tick(5.0);
  GoalAnswer stop = statusOnly(AnswerStatus::kEarlyStop);
  LoopActions as = h.tick(6.0, stop);
  EXPECT_TRUE(h.loop->finished());
  EXPECT_EQ(h.loop->summary().termination, "early_stop");
  EXPECT_EQ(count(as, LoopAction::kCancelGoal), 1u);  // the goal being driven to is preempted
  EXPECT_EQ(count(as, LoopAction::kWriteResults), 1u);
  const LoopAction* last = findLast(as, LoopAction::kSample);
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(last->status.state, "finished");
  EXPECT_EQ(last->status.termination, "early_stop");
  EXPECT_DOUBLE_EQ(h.loop->summary().sim_time_s, 6.0);
  EXPECT_DOUBLE_EQ(h.loop->summary().explored_pct, 40.0);
  EXPECT_EQ(h.loop->record().goals().back().outcome, "preempted");
  EXPECT_TRUE(h.tick(7.0).empty());  // nothing after the end
  EXPECT_TRUE(h.loop->nextStepNeeded().never);
}

TEST(GoalLoop, NoFrontiersWhileIdleEndsTheRunAndWhileDrivingAsksAgain) {
  Harness h(freeRunning());
  h.driveTo(0.0, 2.0, 1.0);
  h.tick(5.0);
  LoopActions as = h.tick(5.1, statusOnly(AnswerStatus::kNoFrontiers));
  EXPECT_FALSE(h.loop->finished());
  EXPECT_EQ(count(as, LoopAction::kCancelGoal), 1u);
  EXPECT_FALSE(h.loop->currentGoal().has_value());
  // ... and asks once more from where the robot is.
  EXPECT_LT(indexOf(as, LoopAction::kCancelGoal), indexOf(as, LoopAction::kRequestGoal));
  EXPECT_EQ(h.loop->record().goals().back().outcome, "preempted");
  as = h.tick(5.3, statusOnly(AnswerStatus::kNoFrontiers));
  EXPECT_TRUE(h.loop->finished());
  EXPECT_EQ(h.loop->summary().termination, "no_frontiers");
  EXPECT_EQ(count(as, LoopAction::kWriteResults), 1u);
}

TEST(GoalLoop, SyncModeResumesTheClockAfterEachGoalAnswer) {
  GoalLoopParams p = freeRunning();
  p.sync = true;
  Harness h(p);
  LoopActions as = h.tick(0.0);
  ASSERT_NE(find(as, LoopAction::kRequestGoal), nullptr);
  EXPECT_TRUE(find(as, LoopAction::kRequestGoal)->pause_sim);  // doc/thesis_choices.md item 7
  as = h.tick(0.0, goalAt(2.0, 1.0));
  EXPECT_EQ(count(as, LoopAction::kResumeSim), 1u);
  EXPECT_LT(indexOf(as, LoopAction::kResumeSim), indexOf(as, LoopAction::kSendGoal));
  // A failed call resumes too, and the next try waits a second.
  h.plannerEnds(true);
  h.tick(3.0);
  GoalAnswer failed;
  failed.ok = false;
  as = h.tick(3.0, failed);
  EXPECT_EQ(count(as, LoopAction::kResumeSim), 1u);
  EXPECT_EQ(count(as, LoopAction::kRequestGoal), 0u);
  EXPECT_EQ(count(h.tick(3.5), LoopAction::kRequestGoal), 0u);
  EXPECT_EQ(count(h.tick(4.1), LoopAction::kRequestGoal), 1u);
}

TEST(GoalLoop, TooManyFailedRequestsEndTheRunAsCrashed) {
  GoalLoopParams p = freeRunning();
  p.max_request_failures = 3;
  Harness h(p);
  GoalAnswer failed;
  for (int k = 0; k < 3; ++k) {
    h.tick(2.0 * k);
    h.tick(2.0 * k + 0.1, failed);
  }
  EXPECT_TRUE(h.loop->finished());
  EXPECT_EQ(h.loop->summary().termination, "crashed");
}

TEST(GoalLoop, ExploreResumeFalsePausesAndTrueResumes) {
  Harness h(freeRunning());
  h.driveTo(0.0, 2.0, 1.0);
  h.loop->onExploreResume(false);
  LoopActions as = h.tick(1.5);
  EXPECT_EQ(count(as, LoopAction::kCancelGoal), 1u);
  EXPECT_TRUE(h.loop->paused());
  const LoopAction* s = nullptr;
  for (const auto& a : as)
    if (a.type == LoopAction::kSample) s = &a;
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->status.state, "paused");
  EXPECT_EQ(h.loop->record().goals().back().outcome, "preempted");
  for (double t = 2.0; t < 10.0; t += 1.0) EXPECT_EQ(count(h.tick(t), LoopAction::kRequestGoal), 0u);
  h.loop->onExploreResume(true);
  as = h.tick(10.0);
  EXPECT_FALSE(h.loop->paused());
  as = h.tick(10.1);
  EXPECT_EQ(count(as, LoopAction::kRequestGoal), 1u);
}

TEST(GoalLoop, AnswerArrivingDuringThePauseIsNotSent) {
  Harness h(freeRunning());
  h.tick(0.0);
  h.loop->onExploreResume(false);
  LoopActions as = h.tick(0.5, goalAt(2.0, 1.0));
  EXPECT_EQ(count(as, LoopAction::kSendGoal), 0u);
  EXPECT_NE(h.loop->decisions().lines().back().find("\"paused\""), std::string::npos);
}

TEST(GoalLoop, ReturnToStartDrivesBackBeforeWritingTheResults) {
  GoalLoopParams p = freeRunning();
  p.return_to_start = true;
  Harness h(p);
  h.driveTo(0.0, 2.0, 1.0);
  h.plannerEnds(true);
  h.tick(4.0);
  LoopActions as = h.tick(4.1, statusOnly(AnswerStatus::kNoFrontiers));
  EXPECT_TRUE(h.loop->returning());
  EXPECT_FALSE(h.loop->finished());
  const LoopAction* back = find(as, LoopAction::kSendGoal);
  ASSERT_NE(back, nullptr);
  EXPECT_DOUBLE_EQ(back->goal.position.x, 0.0);
  ASSERT_NE(find(as, LoopAction::kStatus), nullptr);
  EXPECT_EQ(find(as, LoopAction::kStatus)->status.state, "returning");
  EXPECT_EQ(count(as, LoopAction::kWriteResults), 0u);
  h.planner = PlannerStatus();
  as = h.tick(10.0, std::nullopt, std::nullopt, Point2{1.0, 0.0});
  EXPECT_EQ(count(as, LoopAction::kWriteResults), 0u);
  h.plannerEnds(true);
  as = h.tick(20.0, std::nullopt, std::nullopt, Point2{0.1, 0.0});
  EXPECT_TRUE(h.loop->finished());
  EXPECT_EQ(count(as, LoopAction::kWriteResults), 1u);
  ASSERT_TRUE(h.loop->summary().return_to_start.has_value());
  EXPECT_TRUE(h.loop->summary().return_to_start->reached);
  EXPECT_NEAR(h.loop->summary().return_to_start->distance_m, 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(h.loop->summary().return_to_start->sim_time_s, 20.0);
  // The exploration's measurements end where the exploration did, not after the drive back.
  EXPECT_DOUBLE_EQ(h.loop->summary().sim_time_s, 4.1);
  EXPECT_EQ(h.loop->summary().termination, "no_frontiers");
}

TEST(GoalLoop, ReturnToStartGivesUpWhenTheRobotStopsGettingCloser) {
  GoalLoopParams p = freeRunning();
  p.return_to_start = true;
  Harness h(p);
  h.tick(0.0);
  h.tick(0.1, statusOnly(AnswerStatus::kNoFrontiers));
  ASSERT_TRUE(h.loop->returning());
  LoopActions as;
  for (double t = 1.0; t < 40.0 && !h.loop->finished(); t += 1.0) as = h.tick(t, std::nullopt, std::nullopt, Point2{5.0, 0.0});
  EXPECT_TRUE(h.loop->finished());
  EXPECT_EQ(count(as, LoopAction::kCancelGoal), 1u);
  EXPECT_FALSE(h.loop->summary().return_to_start->reached);
  EXPECT_NEAR(h.loop->summary().return_to_start->distance_m, 5.0, 1e-9);
}

TEST(GoalLoop, TimeLimitEndsTheRun) {
  GoalLoopParams p = freeRunning();
  p.time_limit = 60.0;
  Harness h(p);
  h.driveTo(0.0, 2.0, 1.0);
  for (double t = 0.5; t < 60.0; t += 0.5) h.tick(t);
  EXPECT_FALSE(h.loop->finished());
  LoopActions as = h.tick(60.0);
  EXPECT_TRUE(h.loop->finished());
  EXPECT_EQ(h.loop->summary().termination, "time_limit");
  EXPECT_EQ(count(as, LoopAction::kWriteResults), 1u);
  EXPECT_DOUBLE_EQ(h.loop->summary().sim_time_s, 60.0);
  // One timeseries row per sample period, and the final one.
  EXPECT_EQ(h.loop->record().samples().size(), 62u);
  EXPECT_DOUBLE_EQ(h.loop->record().samples().back().sim_time_s, 60.0);
}

TEST(GoalLoop, GoalReachedAgainWithItsFrontierStillThereIsBlacklisted) {
  GoalLoopParams p = freeRunning();
  p.max_goal_repeats = 2;
  Harness h(p);
  h.driveTo(0.0, 2.0, 1.0);
  h.plannerEnds(true);
  ASSERT_NE(find(h.tick(5.0), LoopAction::kRequestGoal), nullptr);  // reached once: kept choosable
  EXPECT_TRUE(h.loop->blacklist().empty());
  h.planner = PlannerStatus();
  ASSERT_NE(find(h.tick(6.0, goalAt(2.1, 1.0)), LoopAction::kSendGoal), nullptr);  // chosen again
  h.plannerEnds(true);
  h.tick(9.0);
  EXPECT_EQ(h.loop->summary().goals_repeated, 1u);
  EXPECT_EQ(h.loop->blacklist().size(), 1u);
  EXPECT_EQ(h.loop->summary().goals_failed, 0u);
}

TEST(GoalLoop, ShutdownOfAnUnfinishedRunIsACrash) {
  Harness h(freeRunning());
  h.driveTo(0.0, 2.0, 1.0);
  LoopActions as = h.loop->shutdown(h.clock, std::nullopt);
  EXPECT_EQ(h.loop->summary().termination, "crashed");
  EXPECT_EQ(count(as, LoopAction::kWriteResults), 1u);
}

namespace {
LockstepView plannerCount(std::uint64_t received, std::uint64_t finished) {
  LockstepView v;
  v.add("move_base", {"goals_received", "goals_finished"}, {received, finished});
  return v;
}
GoalLoopParams lockstep() {
  GoalLoopParams p = freeRunning();
  p.lockstep = true;
  p.sync = true;
  return p;
}
}  // namespace

TEST(GoalLoop, LockstepGoalIsFinishedByThePlannersCount) {
  Harness h(lockstep());
  h.tick(0.0);
  ASSERT_TRUE(h.loop->awaitsAnswer());  // answered within the step
  LoopActions as = h.answer(goalAt(2.0, 1.0));
  ASSERT_NE(find(as, LoopAction::kSendGoal), nullptr);
  // The action result came in early, but the planner's count for this step has not got there.
  h.loop->onLockstepStep(plannerCount(1, 0), 0);
  h.plannerEnds(true);
  h.tick(1.0);
  EXPECT_TRUE(h.loop->currentGoal().has_value());
  // The count says goal 1 is finished: done now, whatever the result's arrival.
  h.loop->onLockstepStep(plannerCount(1, 1), 0);
  h.tick(2.0);
  EXPECT_FALSE(h.loop->currentGoal().has_value());
  EXPECT_EQ(h.loop->record().goals().back().outcome, "succeeded");
}

TEST(GoalLoop, LockstepAnswersEveryDueRequestWithinTheStep) {
  GoalLoopParams p = lockstep();
  p.precompute_next_goal = false;
  p.preempt_confirmations = 1;
  p.goal_timeout = 100.0;
  Harness h(p);
  h.tick(0.0);
  h.answer(goalAt(2.0, 1.0));
  h.clock.map_count = 2;
  LoopActions as = h.tick(5.0);  // the frontier check is due
  ASSERT_NE(find(as, LoopAction::kRequestGoal), nullptr);
  ASSERT_TRUE(h.loop->awaitsAnswer());
  // Its frontier is gone: preempted, and the next goal asked for within the same step.
  as = h.answer(frontierCheck(8.0, 8.0, 2));
  ASSERT_NE(find(as, LoopAction::kRequestGoal), nullptr);
  EXPECT_TRUE(h.loop->awaitsAnswer());
  as = h.answer(goalAt(6.0, 1.0, 2));
  ASSERT_NE(find(as, LoopAction::kSendGoal), nullptr);
  EXPECT_FALSE(h.loop->awaitsAnswer());
  // The next step wished for: the next sample, or the next frontier check, whichever is first.
  const NextStep n = h.loop->nextStepNeeded();
  EXPECT_FALSE(n.every);
  EXPECT_FALSE(n.never);
  EXPECT_DOUBLE_EQ(n.at, 6.0);  // sampled at 5 s, period 1 s; the check is 5 s later
  // Without a goal timeout (0, the default) no timeout step is wished for: the next sample.
  GoalLoopParams q = p;
  q.goal_timeout = 0.0;
  Harness g(q);
  g.tick(0.0);
  g.answer(goalAt(2.0, 1.0));
  EXPECT_DOUBLE_EQ(g.loop->nextStepNeeded().at, 1.0);
}

TEST(GoalLoop, LockstepExploreResumePausesAndResumes) {
  Harness h(lockstep());
  h.tick(0.0);
  h.answer(goalAt(2.0, 1.0));
  h.loop->onLockstepStep(plannerCount(1, 0), 0);
  h.loop->onExploreResume(false);
  LoopActions as = h.tick(1.0);
  EXPECT_EQ(count(as, LoopAction::kCancelGoal), 1u);
  EXPECT_TRUE(h.loop->paused());
  ASSERT_NE(findLast(as, LoopAction::kSample), nullptr);
  EXPECT_EQ(findLast(as, LoopAction::kSample)->status.state, "paused");
  for (double t = 1.5; t < 5.0; t += 0.5) {
    EXPECT_EQ(count(h.tick(t), LoopAction::kRequestGoal), 0u);
    EXPECT_FALSE(h.loop->awaitsAnswer());
  }
  h.loop->onExploreResume(true);
  h.tick(5.0);
  EXPECT_FALSE(h.loop->paused());
  as = h.tick(5.5);
  EXPECT_EQ(count(as, LoopAction::kRequestGoal), 1u);
  EXPECT_TRUE(h.loop->awaitsAnswer());
}

TEST(GoalLoop, LockstepStepsAreAllNeededBeforeTheStart) {
  RunSummary s;
  GoalLoop loop(lockstep(), s, nullptr);
  EXPECT_TRUE(loop.nextStepNeeded().every);
  loop.start(pose(0, 0));
  EXPECT_FALSE(loop.nextStepNeeded().every);
}

// A planner restarted mid-goal (explore.launch respawns it; its goal count starts again): the goal it
// had fails with that reason, is not blacklisted, and the next goal is finished by the new planner's
// count (doc/navigator.md).
TEST(GoalLoop, LockstepPlannerRestartFailsTheLostGoalAndCountsAfresh) {
  Harness h(lockstep());
  h.plannerEnds(true);  // each finished goal's result: SUCCEEDED (the count decides when)
  h.tick(0.0);
  h.answer(goalAt(2.0, 1.0));
  h.loop->onLockstepStep(plannerCount(1, 1), 0);
  h.tick(1.0);
  h.answer(goalAt(4.0, 1.0));  // goal 2, out at the planner that is then killed
  h.loop->onLockstepStep(plannerCount(2, 1), 0);
  h.tick(2.0);
  ASSERT_TRUE(h.loop->currentGoal().has_value());
  h.loop->onLockstepStep(LockstepView(), 0);  // lost: no answer from the planner in this step
  h.tick(3.0);
  ASSERT_TRUE(h.loop->currentGoal().has_value());
  h.loop->onLockstepStep(plannerCount(0, 0), 0);  // the respawned planner answers
  h.tick(4.0);
  ASSERT_GE(h.loop->record().goals().size(), 2u);
  const GoalRecord& lost = h.loop->record().goals()[1];
  EXPECT_EQ(lost.outcome, "failed");
  EXPECT_EQ(lost.reason, "navigator: move_base restarted and lost the goal");
  EXPECT_EQ(h.loop->summary().goals_failed, 1u);
  EXPECT_TRUE(h.loop->blacklist().empty());
  // The loop asked for the next goal at once; the new planner counts it as its first.
  ASSERT_TRUE(h.loop->awaitsAnswer());
  h.answer(goalAt(6.0, 1.0));
  EXPECT_EQ(h.loop->plannerGoalNumber(), 1u);
  h.loop->onLockstepStep(plannerCount(1, 1), 0);
  h.tick(5.0);
  EXPECT_FALSE(h.loop->currentGoal().has_value());
  EXPECT_EQ(h.loop->record().goals().back().outcome, "succeeded");
}

TEST(GoalLoop, InterruptedOrFailedNextGoalCallsAreCounted) {
  Harness h;
  h.tick(0.0);
  GoalAnswer retried = goalAt(2.0, 1.0);
  retried.interrupted = true;  // the exploration node died; asked again once it was back
  h.tick(0.1, retried);
  EXPECT_TRUE(h.loop->currentGoal().has_value());
  EXPECT_EQ(h.loop->summary().next_goal_failures, 1u);
  EXPECT_EQ(h.loop->summary().termination, "");
}
