// The lockstep handshake without ROS (README "Lockstep"): the barrier that takes "consumer X is done
// with step k" answers and says when step k+1 may start, stage by stage; the counted messages
// (/cmd_vel) it also waits for; the watchdog that lets the simulator go on without a dead consumer;
// the drift-free schedule of periodic work on step stamps.
#include <gtest/gtest.h>

#include <stdexcept>

#include "stage_like_sim/lockstep/lockstep_barrier.h"

using namespace stage_like_sim::lockstep;

namespace {
const Stamp kMs = 1000000;  // ns
LockstepBarrier stack() { return LockstepBarrier({{"grid_slam", 0}, {"move_base", 1}, {"navigator", 2}}); }
}  // namespace

TEST(LockstepBarrier, StagesInOrderAndTheirConsumers) {
  LockstepBarrier b({{"c", 2}, {"a", 0}, {"b", 0}});
  EXPECT_EQ(b.stages(), (std::vector<int>{0, 2}));
  EXPECT_EQ(b.consumersOf(0), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(b.consumersOf(1), std::vector<std::string>{});
  EXPECT_THROW(LockstepBarrier({{"", 0}}), std::invalid_argument);
  EXPECT_THROW(LockstepBarrier({{"x", -1}}), std::invalid_argument);
}

TEST(LockstepBarrier, StepStartsOnlyWhenEveryConsumerIsDone) {
  LockstepBarrier b = stack();
  const Stamp k = 50 * kMs;
  EXPECT_FALSE(b.mayAdvance(k));
  EXPECT_EQ(b.missing(0, k), std::vector<std::string>{"grid_slam"});
  EXPECT_TRUE(b.done("grid_slam", k, {}));
  EXPECT_TRUE(b.stageDone(0, k));
  EXPECT_FALSE(b.stageDone(1, k));
  EXPECT_FALSE(b.mayAdvance(k));
  b.done("move_base", k, {});
  EXPECT_FALSE(b.mayAdvance(k));
  b.done("navigator", k, {});
  EXPECT_TRUE(b.mayAdvance(k));
  // The next step needs new answers from everyone.
  EXPECT_FALSE(b.mayAdvance(k + 50 * kMs));
  EXPECT_EQ(b.missing(2, k + 50 * kMs), std::vector<std::string>{"navigator"});
}

TEST(LockstepBarrier, UnknownConsumersAndStaleAnswersChangeNothing) {
  LockstepBarrier b = stack();
  EXPECT_FALSE(b.done("rviz", 10 * kMs, {}));
  b.done("grid_slam", 20 * kMs, {{"map_stamp", 20 * kMs}});
  b.done("grid_slam", 10 * kMs, {{"map_stamp", 0}});  // reordered: older than the one seen
  for (const ConsumerAnswer& a : b.answers())
    if (a.name == "grid_slam") {
      EXPECT_EQ(a.stamp, 20 * kMs);
      EXPECT_EQ(a.counters.at("map_stamp"), static_cast<std::uint64_t>(20 * kMs));
    }
  // An answer for a later step also answers this one (a consumer never skips a step it was sent,
  // but the barrier need not care).
  EXPECT_TRUE(b.stageDone(0, 15 * kMs));
}

TEST(LockstepBarrier, WaitsForTheAnnouncedCommands) {
  LockstepBarrier b = stack();
  b.received("cmd_vel", 0);
  const Stamp k = 100 * kMs;
  b.done("grid_slam", k, {});
  b.done("move_base", k, {{"cmd_vel", 3}});
  b.done("navigator", k, {});
  // Every consumer is done, but two of the planner's three commands are still on their way.
  b.received("cmd_vel", 1);
  EXPECT_EQ(b.inFlight(), (std::map<std::string, std::uint64_t>{{"cmd_vel", 2}}));
  EXPECT_FALSE(b.mayAdvance(k));
  b.received("cmd_vel", 3);
  EXPECT_TRUE(b.inFlight().empty());
  EXPECT_TRUE(b.mayAdvance(k));
  // More than announced (another publisher, e.g. a teleop) does not block.
  b.received("cmd_vel", 5);
  EXPECT_TRUE(b.mayAdvance(k));
  // Keys the simulator does not count are only passed on.
  b.done("grid_slam", k, {{"map_stamp", 7}});
  EXPECT_TRUE(b.mayAdvance(k));
}

TEST(LockstepBarrier, LostConsumerIsNotWaitedForUntilItAnswersAgain) {
  LockstepBarrier b = stack();
  const Stamp k1 = 50 * kMs, k2 = 100 * kMs, k3 = 150 * kMs;
  b.received("cmd_vel", 4);
  for (const char* n : {"grid_slam", "move_base", "navigator"}) b.done(n, k1, {});
  b.done("grid_slam", k2, {});
  b.done("navigator", k2, {});
  b.done("move_base", k1, {{"cmd_vel", 9}});  // announced commands that never come
  EXPECT_FALSE(b.mayAdvance(k2));
  b.markLost({"move_base"}, k2);
  EXPECT_TRUE(b.lost("move_base"));
  EXPECT_TRUE(b.stageDone(1, k2));
  EXPECT_TRUE(b.inFlight().empty());  // nor its messages
  EXPECT_TRUE(b.mayAdvance(k2));
  // A late answer for an older step does not bring it back...
  b.done("move_base", k1, {});
  EXPECT_TRUE(b.lost("move_base"));
  // ...one for the step it was lost at (or later) does, and from then on it is waited for.
  b.done("move_base", k2, {{"cmd_vel", 4}});
  EXPECT_FALSE(b.lost("move_base"));
  b.done("grid_slam", k3, {});
  b.done("navigator", k3, {});
  EXPECT_FALSE(b.mayAdvance(k3));
  EXPECT_EQ(b.missing(1, k3), std::vector<std::string>{"move_base"});
}

TEST(LockstepBarrier, ConsumerNeverHeardFromCanBeLostAtTheStart) {
  LockstepBarrier b({{"grid_slam", 0}});
  EXPECT_FALSE(b.mayAdvance(0));
  b.markLost({"grid_slam"}, 0);
  EXPECT_TRUE(b.mayAdvance(0));
  b.done("grid_slam", 0, {});  // it came up after all
  EXPECT_FALSE(b.lost("grid_slam"));
  EXPECT_FALSE(b.mayAdvance(50 * kMs));
}

TEST(StepWatchdog, ExpiresAfterTheTimeoutNotCountingSuspendedTime) {
  StepWatchdog w(2.0);
  w.arm(100.0);
  EXPECT_FALSE(w.expired(101.9));
  EXPECT_TRUE(w.expired(102.1));
  w.arm(200.0);  // a new wait starts from zero
  EXPECT_NEAR(w.waited(201.0), 1.0, 1e-12);
  w.suspend(201.0);  // the navigator paused the simulation: waiting for a goal is not a dead consumer
  EXPECT_FALSE(w.expired(260.0));
  EXPECT_TRUE(w.suspended());
  w.resume(260.0);
  EXPECT_NEAR(w.waited(260.5), 1.5, 1e-12);
  EXPECT_FALSE(w.expired(260.9));
  EXPECT_TRUE(w.expired(261.1));
  w.suspend(300.0);
  w.suspend(301.0);  // twice is once
  w.resume(305.0);
  w.resume(306.0);
  EXPECT_NEAR(w.waited(306.0), 306.0 - 200.0 - 59.0 - 5.0, 1e-9);
}

TEST(StepWatchdog, ArmedWhileSuspendedCountsFromTheResume) {
  StepWatchdog w(1.0);
  w.suspend(10.0);
  w.arm(12.0);
  w.resume(20.0);
  EXPECT_NEAR(w.waited(20.5), 0.5, 1e-12);
}

TEST(StepWatchdog, NonPositiveTimeoutNeverExpires) {
  StepWatchdog w(0.0);
  w.arm(0.0);
  EXPECT_FALSE(w.expired(1e9));
}

TEST(PeriodicSchedule, DueAtTheFirstStepThenAtOrAfterEachMultipleOfThePeriod) {
  PeriodicSchedule s(0.1);
  std::vector<Stamp> due;
  for (Stamp t = 50 * kMs; t <= 500 * kMs; t += 50 * kMs)
    if (s.due(t)) due.push_back(t / kMs);
  // On the multiples of 0.1 s after the first step: the scan steps of a 10 Hz laser.
  EXPECT_EQ(due, (std::vector<Stamp>{50, 100, 200, 300, 400, 500}));
  EXPECT_EQ(s.next(), 600 * kMs);
}

TEST(PeriodicSchedule, GapIsOneDueStepAndNoDrift) {
  PeriodicSchedule s(1.0);
  EXPECT_TRUE(s.due(0));
  EXPECT_FALSE(s.due(999 * kMs));
  EXPECT_TRUE(s.due(3500 * kMs));  // the steps in between never came (a pause with no steps)
  EXPECT_EQ(s.next(), 4000 * kMs);
  EXPECT_FALSE(s.due(3950 * kMs));
  EXPECT_TRUE(s.due(4070 * kMs));  // the first step at or after 4 s, and the next multiple after it
  EXPECT_EQ(s.next(), 5000 * kMs);
  EXPECT_THROW(PeriodicSchedule(0.0), std::invalid_argument);
}

TEST(LockstepBarrier, ReleasesScanStepsAndTheStepsSomeConsumerNeeds) {
  LockstepBarrier b = stack();
  const Stamp k = 100 * kMs;
  // Nobody has said what it needs: every step.
  EXPECT_TRUE(b.needsRelease(k + 50 * kMs, false));
  b.done("grid_slam", k, {{LockstepBarrier::kNextKey, ~0ull}});      // scans only
  b.done("move_base", k, {{LockstepBarrier::kNextKey, 200 * kMs}});  // its next control cycle
  EXPECT_TRUE(b.needsRelease(k + 50 * kMs, false));                   // the navigator still says nothing
  b.done("navigator", k, {{LockstepBarrier::kNextKey, 1100 * kMs}});  // its next sample
  EXPECT_FALSE(b.needsRelease(150 * kMs, false));
  EXPECT_TRUE(b.needsRelease(150 * kMs, true));  // a scan step
  EXPECT_TRUE(b.needsRelease(200 * kMs, false));
  EXPECT_TRUE(b.needsRelease(250 * kMs, false));  // at or after: a step that only comes later still does
  // A lost consumer's wish no longer counts.
  b.markLost({"move_base"}, k);
  EXPECT_FALSE(b.needsRelease(250 * kMs, false));
  EXPECT_TRUE(b.needsRelease(1100 * kMs, false));
}
