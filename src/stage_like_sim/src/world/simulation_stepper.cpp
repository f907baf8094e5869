#include "stage_like_sim/world/simulation_stepper.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace stage_like_sim {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string format(const char* fmt, const std::string& names, double a, double b = 0.0) {
  char buf[512];
  std::snprintf(buf, sizeof buf, fmt, names.c_str(), a, b);
  return buf;
}

}  // namespace

SimulationStepper::SimulationStepper(Simulation& sim, const StepperParams& params)
    : sim_(sim),
      p_(params),
      pacer_(params.real_time_factor, params.max_lag),
      barrier_(params.lockstep ? params.consumers : std::map<std::string, int>{}),
      watchdog_(params.lockstep_start_timeout),
      phase_(params.lockstep ? Phase::kFirstStep : Phase::kFree),
      last_clock_wall_(-std::numeric_limits<double>::infinity()) {
  barrier_.received("cmd_vel", 0);
}

bool SimulationStepper::onCommand(double linear, double angular) {
  const bool finite = std::isfinite(linear) && std::isfinite(angular);
  if (finite) sim_.setCommand(linear, angular);
  // Counted before the next turn can look at the barrier, so no step starts without it.
  if (p_.lockstep) barrier_.received("cmd_vel", ++cmd_received_);
  return finite;
}

SimulationStepper::Answer SimulationStepper::onDone(const std::string& consumer, lockstep::Stamp stamp,
                                                    const lockstep::Counters& counters) {
  if (counters.count(lockstep::LockstepBarrier::kOwnStepTopic) && p_.consumers.count(consumer))
    own_topic_.insert(consumer);
  const bool was_lost = barrier_.lost(consumer);
  if (!barrier_.done(consumer, stamp, counters)) return Answer::kUnknownConsumer;
  return was_lost && !barrier_.lost(consumer) ? Answer::kRejoined : Answer::kAccepted;
}

void SimulationStepper::resume() {
  if (!paused_) return;
  paused_ = false;
  reanchor_ = true;
}

StepperActions SimulationStepper::next(double wall) {
  StepperActions a;
  if (!started_) {
    pacer_.anchor(wall, sim_.time());
    started_ = true;
  }
  switch (phase_) {
    case Phase::kFree:
      if (paused_) a.sleep = 0.001;
      else stepPhysics(wall, false, a);
      break;
    case Phase::kFirstStep:
      if (stepPhysics(wall, true, a) && (a.step->ev.scan || a.step->ev.odom)) {
        held_ = *a.step;
        phase_ = Phase::kJoining;
        watchdog_.arm(wall);
      }
      if (paused_) a.sleep += 0.001;
      break;
    case Phase::kJoining:
      join(wall, a);
      break;
    case Phase::kAwaitAnswers:
      awaitAnswers(wall, a);
      break;
    case Phase::kToNextRelease:
      toNextRelease(wall, a);
      break;
  }
  return a;
}

bool SimulationStepper::stepPhysics(double wall, bool hold_data, StepperActions& a) {
  if (reanchor_) {
    reanchor_ = false;
    pacer_.anchor(wall, sim_.time());
  }
  const RealTimePacer::Decision pace = pacer_.check(wall, sim_.time(), sim_.config().physics_dt);
  if (pace.wait > 0) {
    a.sleep = std::min(pace.wait, 0.01);  // short, so a pause or shutdown is noticed
    return false;
  }
  // In lockstep waiting for the consumers is the point; only the free-running mode warns.
  a.fell_behind = pace.fell_behind && !p_.lockstep;
  if (paused_) return false;
  StepOutputs o;
  o.ev = sim_.step();
  o.t = sim_.time();
  o.truth = sim_.truePose();
  o.odom = sim_.odomPose();
  o.v = sim_.linearVelocity();
  o.w = sim_.angularVelocity();
  o.stall = sim_.stalledSinceLastOdom();
  if (o.ev.scan) o.ranges = sim_.ranges();
  // In lockstep the clock moves only to the steps the consumers are released for (the first one,
  // then scans and the steps someone announced): no node handles a step in between, and each
  // /clock message reaches every node of the stack, so the passed steps' clock was pure cost.
  if (p_.lockstep && (o.ev.scan || o.ev.odom))
    o.release = hold_data || barrier_.needsRelease(stepStamp(o.t), o.ev.scan);
  o.clock = p_.lockstep ? o.release
                        : (o.ev.scan || o.ev.odom || wall - last_clock_wall_ >= 1.0 / p_.clock_max_wall_rate);
  if (o.clock) last_clock_wall_ = wall;
  // The first lockstep step's messages wait until every consumer has joined (doc/lockstep.md, Start).
  o.data = !hold_data;
  a.step = std::move(o);
  return true;
}

void SimulationStepper::join(double wall, StepperActions& a) {
  std::vector<std::string> owed;
  for (int s : barrier_.stages())
    for (const auto& n : barrier_.missing(s, 0)) owed.push_back(n);
  if (!owed.empty()) {
    if (!watchdog_.expired(wall)) {
      a.wait = 0.005;
      return;
    }
    ++timeouts_;
    a.logs.push_back({StepperLog::kError,
                      format("LOCKSTEP WATCHDOG: %s did not join within %.0f s; starting without them (this run is no "
                             "longer reproducible)", joined(owed), watchdog_.timeout())});
    barrier_.markLost(owed, 0);
  }
  a.logs.push_back({StepperLog::kInfo, "lockstep: every consumer has joined; starting the clock"});
  held_.clock = false;  // went out with the step
  held_.data = true;
  a.step = held_;
  beginStep(held_, wall, a);
}

void SimulationStepper::awaitAnswers(double wall, StepperActions& a) {
  if (paused_) {  // the navigator's pause (doc/thesis_choices.md item 7): no step, and no watchdog either
    watchdog_.suspend(wall);
    a.wait = 0.002;
    return;
  }
  watchdog_.resume(wall);
  const std::vector<int>& stages = barrier_.stages();
  const std::vector<std::string> owed = barrier_.missing(stages[stage_index_], step_stamp_);
  const auto in_flight = barrier_.inFlight();
  if (!owed.empty() || (stage_index_ + 1 == stages.size() && !in_flight.empty())) {
    if (!watchdog_.expired(wall)) {
      a.wait = 0.002;
      return;
    }
    ++timeouts_;
    if (!owed.empty()) {
      a.logs.push_back({StepperLog::kError,
                        format("LOCKSTEP WATCHDOG: no answer from %s for the step at %.3f s after %.0f s; going on "
                               "without them (this run is no longer reproducible)",
                               joined(owed), static_cast<double>(step_stamp_) * 1e-9, watchdog_.timeout())});
      barrier_.markLost(owed, step_stamp_);
    } else {
      a.logs.push_back({StepperLog::kError,
                        format("LOCKSTEP WATCHDOG: %s announced /cmd_vel message(s) did not arrive within %.0f s; "
                               "going on without them (this run is no longer reproducible)",
                               std::to_string(in_flight.begin()->second), watchdog_.timeout())});
      cmd_received_ += in_flight.begin()->second;
      barrier_.received("cmd_vel", cmd_received_);
    }
    watchdog_.arm(wall);
    return;
  }
  if (stage_index_ + 1 < stages.size()) {
    release(stage_index_ + 1, wall, a);
    return;
  }
  phase_ = Phase::kToNextRelease;  // every stage answered: the clock may move, in this same turn
  toNextRelease(wall, a);
}

void SimulationStepper::toNextRelease(double wall, StepperActions& a) {
  if (paused_) {
    a.sleep = 0.001;
    return;
  }
  // A step no consumer needs (no scan, before everyone's announced next step) is published and
  // passed: they read its messages with the next release.
  if (!stepPhysics(wall, false, a) || !a.step->release) return;
  beginStep(*a.step, wall, a);
}

void SimulationStepper::beginStep(const StepOutputs& o, double wall, StepperActions& a) {
  step_t_ = o.t;
  step_stamp_ = stepStamp(o.t);
  step_ev_ = o.ev;
  ++steps_;
  phase_ = Phase::kAwaitAnswers;
  release(0, wall, a);
}

void SimulationStepper::release(std::size_t index, double wall, StepperActions& a) {
  const int stage = barrier_.stages()[index];
  StepRelease r;
  r.t = step_t_;
  r.stamp = step_stamp_;
  r.stage = stage;
  r.consumers = barrier_.consumersOf(stage);
  r.scan = step_ev_.scan;
  r.odom = step_ev_.odom;
  r.timeouts = timeouts_;
  r.done = barrier_.answers();
  for (const auto& c : r.consumers) {
    if (own_topic_.count(c)) r.own_topic.push_back(c);
    else r.shared = true;
  }
  a.release = std::move(r);
  stage_index_ = index;
  watchdog_.setTimeout(p_.lockstep_timeout);
  watchdog_.arm(wall);
}

}  // namespace stage_like_sim
