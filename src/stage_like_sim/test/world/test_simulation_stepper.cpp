// The simulator's loop without ROS (simulation_stepper.h; doc/lockstep.md): the lockstep clock waits
// for every consumer and for the announced /cmd_vel, a pause holds it (and the watchdog), the command
// timeout stops the robot, the outputs come at their rates, a factor of 0 never waits, the watchdog
// goes on without a consumer that does not answer.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "stage_like_sim/world/simulation_stepper.h"
#include "test_helpers.h"

using namespace stage_like_sim;
using lockstep::Stamp;

namespace {

// A 4 m x 4 m room with the robot in the middle.
std::unique_ptr<Simulation> makeSim(SimulationConfig c = SimulationConfig()) {
  std::vector<std::string> rows(40, "#" + std::string(38, '.') + "#");
  rows.front() = rows.back() = std::string(40, '#');
  return std::make_unique<Simulation>(test_helpers::gridFromAscii(rows, 0.1), Pose2D{2.0, 2.0, 0.0}, c);
}

StepperParams lockstepParams(const std::map<std::string, int>& consumers) {
  StepperParams p;
  p.real_time_factor = 0.0;
  p.lockstep = true;
  p.consumers = consumers;
  return p;
}

// Turns of the loop at `wall` until a stage is released (at most `turns`).
StepperActions untilRelease(SimulationStepper& s, double wall, int turns = 1000) {
  StepperActions a;
  for (int i = 0; i < turns; ++i) {
    a = s.next(wall);
    if (a.release) break;
  }
  return a;
}

// Free-running turns until the simulated time reaches `t`; the last turn that stepped. Bounded, so a
// stepper that never steps fails the test instead of hanging it.
StepperActions runTo(SimulationStepper& s, const Simulation& sim, double t) {
  StepperActions last;
  for (int i = 0; i < 100000 && sim.time() < t - 1e-9; ++i) {
    StepperActions a = s.next(0.0);
    if (a.step) last = std::move(a);
  }
  return last;
}

// Lockstep up to the first release: the first step, every consumer's join answer.
Stamp joinAll(SimulationStepper& s, const std::vector<std::string>& names) {
  for (int i = 0; i < 1000 && !s.next(0.0).step.value_or(StepOutputs()).clock; ++i) {
  }
  for (const auto& n : names) s.onDone(n, 0, {});
  const StepperActions a = s.next(0.0);
  return a.release ? a.release->stamp : lockstep::kNoStamp;
}

}  // namespace

TEST(SimulationStepper, StampsRoundAsRosTimeDoes) {
  EXPECT_EQ(stepStamp(0.05), 50000000);
  EXPECT_EQ(stepStamp(2684.51), 2684510000000LL);
  EXPECT_EQ(stepStamp(0.9999999999), 1000000000);  // the nanoseconds carry into the seconds
}

TEST(SimulationStepper, TheLockstepClockWaitsUntilEveryConsumerHasAnswered) {
  auto sim = makeSim();
  SimulationStepper s(*sim, lockstepParams({{"slam", 0}, {"planner", 1}}));
  // Physics to the first step with messages: its clock goes out, its messages wait for the joins.
  StepperActions a;
  for (int i = 0; i < 1000 && !(a.step && a.step->clock); ++i) a = s.next(0.0);
  ASSERT_TRUE(a.step && a.step->clock);
  EXPECT_FALSE(a.step->data);
  const double t0 = sim->time();
  EXPECT_NEAR(t0, 0.05, 1e-12);  // the first odometry at 20 Hz

  for (int i = 0; i < 10; ++i) {
    a = s.next(1.0);
    EXPECT_GT(a.wait, 0.0);
    EXPECT_FALSE(a.release || a.step);
  }
  s.onDone("slam", 0, {});
  a = s.next(1.0);
  EXPECT_FALSE(a.release);
  s.onDone("planner", 0, {});
  a = s.next(1.0);
  ASSERT_TRUE(a.release);
  ASSERT_TRUE(a.step);  // the held messages of the first step, now
  EXPECT_TRUE(a.step->data && !a.step->clock);
  EXPECT_EQ(a.release->stage, 0);
  EXPECT_EQ(a.release->consumers, std::vector<std::string>{"slam"});
  const Stamp k = a.release->stamp;
  EXPECT_EQ(k, stepStamp(t0));

  // Stage 1 is released only after stage 0 has answered, and the clock stands meanwhile.
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(s.next(2.0).release);
  s.onDone("slam", k, {});
  a = s.next(2.0);
  ASSERT_TRUE(a.release);
  EXPECT_EQ(a.release->consumers, std::vector<std::string>{"planner"});
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(s.next(2.0).step);
  // The planner is done but announces a /cmd_vel that has not arrived: still no step.
  s.onDone("planner", k, {{"cmd_vel", 1}});
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(s.next(2.0).step);
  EXPECT_EQ(sim->time(), t0);
  EXPECT_TRUE(s.onCommand(0.2, 0.0));
  a = untilRelease(s, 2.0);
  ASSERT_TRUE(a.release);
  EXPECT_GT(sim->time(), t0);
  EXPECT_EQ(a.release->stamp, stepStamp(sim->time()));
  EXPECT_EQ(a.release->stage, 0);
  EXPECT_TRUE(a.step && a.step->clock && a.step->data);
  EXPECT_EQ(s.stepsReleased(), 2);
  EXPECT_EQ(s.timeouts(), 0u);
}

TEST(SimulationStepper, ThePassedStepsGetNoClock) {
  auto sim = makeSim();
  SimulationStepper s(*sim, lockstepParams({{"slam", 0}}));
  Stamp k = joinAll(s, {"slam"});
  ASSERT_EQ(k, stepStamp(0.05));
  s.onDone("slam", k, {});  // announcing nothing: every step is needed
  StepperActions a = untilRelease(s, 0.0);
  ASSERT_TRUE(a.release);
  k = a.release->stamp;
  ASSERT_EQ(k, stepStamp(0.1));
  // Asking for nothing before 0.3 s: the odometry step at 0.15 s publishes its messages only, and
  // the scan at 0.2 s is released anyway (grid_slam integrates every scan).
  s.onDone("slam", k, {{lockstep::LockstepBarrier::kNextKey, static_cast<std::uint64_t>(stepStamp(0.3))}});
  int data = 0, clocks = 0;
  a = StepperActions();
  for (int i = 0; i < 1000 && !a.release; ++i) {
    a = s.next(0.0);
    if (a.step && a.step->data && (a.step->ev.odom || a.step->ev.scan)) ++data;
    if (a.step && a.step->clock) ++clocks;
  }
  ASSERT_TRUE(a.release);
  EXPECT_EQ(a.release->stamp, stepStamp(0.2));
  EXPECT_EQ(data, 2);
  EXPECT_EQ(clocks, 1);
}

TEST(SimulationStepper, APauseHoldsTheClockAndTheWatchdog) {
  auto sim = makeSim();
  SimulationStepper s(*sim, lockstepParams({{"navigator", 0}}));
  const Stamp k = joinAll(s, {"navigator"});
  ASSERT_NE(k, lockstep::kNoStamp);
  const double t0 = sim->time();
  // The navigator computes a goal before it answers: the clock stands, for far longer than the
  // watchdog's 30 s, and the navigator is not given up on.
  s.pause();
  for (double wall = 0.0; wall < 100.0; wall += 1.0) {
    const StepperActions a = s.next(wall);
    EXPECT_FALSE(a.step || a.release);
    EXPECT_TRUE(a.logs.empty());
  }
  EXPECT_EQ(s.timeouts(), 0u);
  s.onDone("navigator", k, {});
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(s.next(100.0).step);  // answered, but still paused
  EXPECT_EQ(sim->time(), t0);
  s.resume();
  const StepperActions a = untilRelease(s, 100.0);
  ASSERT_TRUE(a.release);
  EXPECT_GT(sim->time(), t0);

  // Free-running too: no physics while paused.
  auto free_sim = makeSim();
  StepperParams p;
  p.real_time_factor = 0.0;
  SimulationStepper f(*free_sim, p);
  f.pause();
  for (int i = 0; i < 10; ++i) {
    const StepperActions b = f.next(0.0);
    EXPECT_FALSE(b.step);
    EXPECT_GT(b.sleep, 0.0);
  }
  EXPECT_EQ(free_sim->time(), 0.0);
  f.resume();
  EXPECT_TRUE(f.next(0.0).step);
}

TEST(SimulationStepper, TheCommandTimeoutStopsTheRobot) {
  SimulationConfig c;
  c.cmd_vel_timeout = 0.5;
  auto sim = makeSim(c);
  StepperParams p;
  p.real_time_factor = 0.0;
  SimulationStepper s(*sim, p);
  EXPECT_TRUE(s.onCommand(0.3, 0.0));
  StepperActions a = runTo(s, *sim, 0.45);
  ASSERT_TRUE(a.step);
  EXPECT_NEAR(a.step->v, 0.3, 1e-9);
  // A non-finite command is refused and does not renew the last one.
  EXPECT_FALSE(s.onCommand(std::numeric_limits<double>::quiet_NaN(), 0.0));
  a = runTo(s, *sim, 1.5);
  ASSERT_TRUE(a.step);
  EXPECT_EQ(a.step->v, 0.0);
  const double x = a.step->truth.x;
  EXPECT_GT(x, 2.1);
  a = runTo(s, *sim, 2.5);
  ASSERT_TRUE(a.step);
  EXPECT_EQ(a.step->truth.x, x);
}

TEST(SimulationStepper, OutputsAreDueAtTheirPeriods) {
  SimulationConfig c;
  c.laser_rate = 5.0;
  c.odom_rate = 10.0;
  auto sim = makeSim(c);
  StepperParams p;
  p.real_time_factor = 0.0;
  p.clock_max_wall_rate = 100.0;  // /clock of a step without messages once 0.01 wall s have passed
  SimulationStepper s(*sim, p);
  int scans = 0, odoms = 0, quiet_clocks = 0;
  double last_clock = -1.0;
  for (int i = 0; i < 200; ++i) {  // 2 simulated s at 100 Hz, 4 wall ms per step
    const double wall = 0.004 * i;
    const StepperActions a = s.next(wall);
    ASSERT_TRUE(a.step);
    EXPECT_TRUE(a.step->data);
    scans += a.step->ev.scan;
    odoms += a.step->ev.odom;
    if (a.step->ev.scan) EXPECT_EQ(a.step->ranges.size(), 541u);
    else EXPECT_TRUE(a.step->ranges.empty());
    if (a.step->ev.scan || a.step->ev.odom) {
      EXPECT_TRUE(a.step->clock);
    } else if (i > 0) {
      EXPECT_EQ(a.step->clock, wall - last_clock >= 0.01) << "step " << i;
      quiet_clocks += a.step->clock;
    }
    if (a.step->clock) last_clock = wall;
  }
  EXPECT_EQ(scans, 10);
  EXPECT_EQ(odoms, 20);
  EXPECT_GT(quiet_clocks, 40);  // about 3 of the 9 steps between two odometry steps
}

TEST(SimulationStepper, RealTimeFactorZeroNeverWaits) {
  auto sim = makeSim();
  StepperParams p;
  p.real_time_factor = 0.0;
  SimulationStepper s(*sim, p);
  for (int i = 0; i < 1000; ++i) {  // the wall clock standing still
    const StepperActions a = s.next(5.0);
    EXPECT_TRUE(a.step);
    EXPECT_EQ(a.sleep, 0.0);
    EXPECT_EQ(a.wait, 0.0);
  }
  EXPECT_NEAR(sim->time(), 10.0, 1e-9);

  // At 1x the same standing wall clock holds the second step.
  auto paced = makeSim();
  p.real_time_factor = 1.0;
  SimulationStepper r(*paced, p);
  StepperActions a = r.next(5.0);
  EXPECT_FALSE(a.step);
  EXPECT_NEAR(a.sleep, 0.01, 1e-9);
  EXPECT_TRUE(r.next(5.015).step);   // the step to 0.01 s is due
  EXPECT_FALSE(r.next(5.015).step);  // the one to 0.02 s is not
}

TEST(SimulationStepper, TheWatchdogGoesOnWithoutASilentConsumer) {
  auto sim = makeSim();
  StepperParams p = lockstepParams({{"slam", 0}, {"navigator", 1}});
  p.lockstep_start_timeout = 10.0;
  p.lockstep_timeout = 5.0;
  SimulationStepper s(*sim, p);
  for (int i = 0; i < 1000 && !s.next(0.0).step.value_or(StepOutputs()).clock; ++i) {
  }
  // slam listens on its own topic; the navigator never joins.
  EXPECT_EQ(s.onDone("slam", 0, {{lockstep::LockstepBarrier::kOwnStepTopic, 1}}),
            SimulationStepper::Answer::kAccepted);
  EXPECT_EQ(s.onDone("rviz", 0, {}), SimulationStepper::Answer::kUnknownConsumer);
  EXPECT_FALSE(s.next(9.0).release);
  StepperActions a = s.next(10.5);
  ASSERT_TRUE(a.release);
  EXPECT_EQ(s.timeouts(), 1u);
  ASSERT_FALSE(a.logs.empty());
  EXPECT_EQ(a.logs.front().level, StepperLog::kError);
  EXPECT_NE(a.logs.front().text.find("navigator did not join"), std::string::npos);
  EXPECT_EQ(a.release->own_topic, std::vector<std::string>{"slam"});
  EXPECT_FALSE(a.release->shared);
  const Stamp k = a.release->stamp;
  s.onDone("slam", k, {});
  a = s.next(11.0);
  ASSERT_TRUE(a.release);
  EXPECT_TRUE(a.release->shared);  // the navigator's stage, on /simulator/step
  EXPECT_EQ(a.release->timeouts, 1u);
  // The navigator is lost: its stage no longer waits for it.
  a = untilRelease(s, 11.0);
  ASSERT_TRUE(a.release);
  EXPECT_GT(a.release->stamp, k);
  // Its next answer makes it a consumer again, waited for by the 5 s stage watchdog.
  const Stamp k1 = a.release->stamp;
  EXPECT_EQ(s.onDone("navigator", k1, {}), SimulationStepper::Answer::kRejoined);
  s.onDone("slam", k1, {});
  a = s.next(11.0);
  ASSERT_TRUE(a.release);
  EXPECT_EQ(a.release->stage, 1);  // the navigator has answered for it already
  a = untilRelease(s, 11.0);
  ASSERT_TRUE(a.release);
  const Stamp k2 = a.release->stamp;
  EXPECT_GT(k2, k1);
  s.onDone("slam", k2, {});
  a = s.next(11.0);
  ASSERT_TRUE(a.release);
  EXPECT_EQ(a.release->stage, 1);
  a = s.next(15.0);  // 4 of the 5 s
  EXPECT_FALSE(a.step);
  EXPECT_TRUE(a.logs.empty());
  a = s.next(16.5);
  EXPECT_EQ(s.timeouts(), 2u);
  ASSERT_FALSE(a.logs.empty());
  EXPECT_NE(a.logs.front().text.find("no answer from navigator for the step at 0.150 s"), std::string::npos);
  a = untilRelease(s, 16.5);
  ASSERT_TRUE(a.release);
  EXPECT_GT(a.release->stamp, k2);
}
