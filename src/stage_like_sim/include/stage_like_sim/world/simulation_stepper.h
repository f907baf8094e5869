// The simulator's loop without ROS (doc/simulator.md, Time; doc/lockstep.md): when the next physics
// step may run (the real-time factor, a pause, in lockstep every consumer's answer for the previous
// step), what it produces and which of its messages go out now. The robot itself (command timeout,
// collision, odometry noise, sensor rates) is Simulation's; this class only decides when to step it.
//
// The node feeds it /cmd_vel, the consumers' answers, pause and resume, calls next() in its loop with
// the wall time and carries out what comes back: logs, the step's publications, a stage's release,
// then a sleep or a wait for the next event. Not thread-safe: the node calls everything under one
// mutex, and holds it while it publishes a step, so once pause() has returned no later step appears.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "stage_like_sim/lockstep/lockstep_barrier.h"
#include "stage_like_sim/world/real_time_pacer.h"
#include "stage_like_sim/world/simulation.h"

namespace stage_like_sim {

struct StepperParams {
  double real_time_factor = 10.0;       // 0 = as fast as possible
  double max_lag = 0.5;                 // wall s of backlog before the pacer gives up catching up
  double clock_max_wall_rate = 500.0;   // free-running: /clock of a step without messages, per wall s
  bool lockstep = false;
  std::map<std::string, int> consumers;  // lockstep: consumer name -> stage
  double lockstep_timeout = 30.0;        // wall s a stage may take before its missing consumers are lost
  double lockstep_start_timeout = 120.0; // wall s for every consumer to join
};

// What one physics step produced, for its publications.
struct StepOutputs {
  Simulation::Events ev;
  double t = 0.0, v = 0.0, w = 0.0;
  Pose2D truth, odom;
  bool stall = false;
  std::vector<float> ranges;  // the scan, when ev.scan
  bool release = false;       // lockstep: the consumers are released for this step
  bool clock = false;         // publish /clock at t
  bool data = false;          // publish the messages of ev (odometry, tf, ground truth, stall; scan), stamped t
};

// One /simulator/step message: the current step released to one stage of consumers.
struct StepRelease {
  double t = 0.0;  // the step's time (the message stamp)
  lockstep::Stamp stamp = 0;
  int stage = 0;
  std::vector<std::string> consumers;
  bool scan = false, odom = false;
  std::uint32_t timeouts = 0;                   // watchdog expiries so far
  std::vector<lockstep::ConsumerAnswer> done;   // every consumer's newest answer
  std::vector<std::string> own_topic;           // consumers of the stage that get it on /simulator/step/<name>
  bool shared = false;                          // ... and whether someone gets it on /simulator/step
};

struct StepperLog {
  enum Level { kInfo, kError } level;
  std::string text;
};

// What the node does after one turn of the loop, in this order.
struct StepperActions {
  std::vector<StepperLog> logs;
  bool fell_behind = false;  // free-running: the real-time factor cannot be kept (warn, throttled)
  std::optional<StepOutputs> step;
  std::optional<StepRelease> release;
  double sleep = 0.0;  // wall s to sleep (without the lock) before the next turn
  double wait = 0.0;   // wall s to wait for an event (an answer, a /cmd_vel, resume) before the next turn
};

class SimulationStepper {
 public:
  // `sim` outlives the stepper. Throws std::invalid_argument on a bad consumer (LockstepBarrier).
  SimulationStepper(Simulation& sim, const StepperParams& params);

  // A /cmd_vel. Applied if finite (false otherwise); in lockstep counted either way, since the
  // planner announces every one it sent and the barrier waits for that many.
  bool onCommand(double linear, double angular);

  enum class Answer { kAccepted, kRejoined, kUnknownConsumer };
  // A consumer's /simulator/step_done. kRejoined: it had been marked lost and is waited for again.
  Answer onDone(const std::string& consumer, lockstep::Stamp stamp, const lockstep::Counters& counters);

  // /simulator/pause and /simulator/resume: no physics step and no watchdog while paused; after a
  // resume the pacer starts again from the present instead of catching up on the pause.
  void pause() { paused_ = true; }
  void resume();
  bool paused() const { return paused_; }

  // One turn of the loop at `wall` (seconds of a steady clock); the first turn anchors the pacer.
  StepperActions next(double wall);

  const std::vector<int>& stages() const { return barrier_.stages(); }
  long long stepsReleased() const { return steps_; }
  std::uint32_t timeouts() const { return timeouts_; }

 private:
  enum class Phase {
    kFree,           // no lockstep: step whenever the pacer allows
    kFirstStep,      // lockstep: physics to the first step with messages, its clock out, the rest held
    kJoining,        // every consumer answers for stamp 0 before the first step's messages go out
    kAwaitAnswers,   // the current step is released stage by stage until everyone has answered
    kToNextRelease,  // physics to the next step some consumer needs
  };
  // One physics step if the pacer and the pause allow it (into a.step); false otherwise.
  bool stepPhysics(double wall, bool hold_data, StepperActions& a);
  void join(double wall, StepperActions& a);
  void awaitAnswers(double wall, StepperActions& a);
  void toNextRelease(double wall, StepperActions& a);
  void beginStep(const StepOutputs& o, double wall, StepperActions& a);
  void release(std::size_t index, double wall, StepperActions& a);

  Simulation& sim_;
  StepperParams p_;
  RealTimePacer pacer_;
  lockstep::LockstepBarrier barrier_;
  lockstep::StepWatchdog watchdog_;
  Phase phase_;
  bool started_ = false, paused_ = false, reanchor_ = false;
  double last_clock_wall_;
  std::uint64_t cmd_received_ = 0;
  std::set<std::string> own_topic_;
  StepOutputs held_;  // the first step, until every consumer has joined
  double step_t_ = 0.0;
  lockstep::Stamp step_stamp_ = 0;
  Simulation::Events step_ev_;
  std::size_t stage_index_ = 0;
  long long steps_ = 0;
  std::uint32_t timeouts_ = 0;
};

// ros::Time(t).toNSec() without ROS, rounded as ros::Time::fromSec rounds: the stamp a consumer sends
// back for the step must compare equal (the node's gtest checks it against ros::Time).
inline lockstep::Stamp stepStamp(double t) {
  const auto sec = static_cast<std::uint32_t>(static_cast<std::int64_t>(std::floor(t)));
  const auto nsec = static_cast<std::uint32_t>(std::round((t - sec) * 1e9));
  const std::int64_t k = 1000000000;
  return (static_cast<std::int64_t>(sec) + nsec / k) * k + nsec % k;
}

}  // namespace stage_like_sim
