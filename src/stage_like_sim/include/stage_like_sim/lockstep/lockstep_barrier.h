// Lockstep (doc/interfaces.md, "Lockstep is what sync:=true means"; README "Lockstep"): the simulator's side
// of the handshake, without ROS. The simulator publishes a step (its clock standing at one stamp),
// releases the consumers stage by stage (stage 0 first, so a later stage reads what the earlier ones
// published for the same step), and moves on only when every consumer of every stage has said
// "done with this step" and every message the consumers announced for the simulator (/cmd_vel) has
// arrived. A consumer that does not answer within the watchdog's time is marked lost, so nothing
// waits for it forever; it is waited for again from its next answer on.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace stage_like_sim {
namespace lockstep {

// A step's time in integer nanoseconds (ros::Time::toNSec()), so the same step compares equal everywhere.
using Stamp = std::int64_t;
constexpr Stamp kNoStamp = -1;

// What a consumer announces with each answer: how many messages of a kind it has published, or the
// stamp of its newest one (e.g. "cmd_vel" -> 42, "map_stamp" -> ns).
using Counters = std::map<std::string, std::uint64_t>;

struct ConsumerAnswer {
  std::string name;
  int stage = 0;
  Stamp stamp = kNoStamp;  // the newest step it is done with (kNoStamp: not heard from yet)
  Counters counters;
  bool lost = false;
};

class LockstepBarrier {
 public:
  // consumers: name -> stage (>= 0). Throws std::invalid_argument on an empty name or a negative stage.
  explicit LockstepBarrier(const std::map<std::string, int>& consumers);

  // The stages that have consumers, in release order.
  const std::vector<int>& stages() const { return stages_; }
  // The consumers of `stage`, by name.
  std::vector<std::string> consumersOf(int stage) const;

  // "`consumer` is done with the step at `stamp`" (and has published `counters` so far). Answers for
  // older steps than one already seen are ignored, so a repeated or reordered answer changes nothing.
  // False for a name that is not a consumer.
  bool done(const std::string& consumer, Stamp stamp, const Counters& counters);

  // The simulator's own count of a kind of message it has received (e.g. "cmd_vel").
  void received(const std::string& key, std::uint64_t count);
  // Messages of the counted kinds that consumers announced but that have not arrived: key -> missing.
  std::map<std::string, std::uint64_t> inFlight() const;

  // The consumers of `stage` that still owe an answer for `stamp` (lost ones are not waited for).
  std::vector<std::string> missing(int stage, Stamp stamp) const;
  bool stageDone(int stage, Stamp stamp) const { return missing(stage, stamp).empty(); }
  // May the step after `stamp` start: every stage done with it and every announced message arrived.
  bool mayAdvance(Stamp stamp) const;

  // The watchdog expired while waiting for `stamp`: stop waiting for these consumers. Each rejoins
  // with its first answer for `stamp` or a later step.
  void markLost(const std::vector<std::string>& names, Stamp stamp);
  bool lost(const std::string& name) const;

  // Every consumer's newest answer (the simulator passes them on with the next release).
  std::vector<ConsumerAnswer> answers() const;

  // Is the step at `stamp` one the consumers must handle? A consumer announces under kNextKey the
  // earliest step it needs next (its control cycle, its next sample, ...); one that announces
  // nothing needs every step. Steps with a scan always count (grid_slam integrates every one). The
  // other steps' messages go out without a release: the consumers read them at the next one (same
  // topic, same order), and the clock only stands still where someone has work.
  bool needsRelease(Stamp stamp, bool scan) const;
  static constexpr const char* kNextKey = "next_step";
  // In a consumer's join answer (stamp 0): it listens on /simulator/step/<its name>, where the
  // simulator then sends its stage's messages instead of on the shared /simulator/step.
  static constexpr const char* kOwnStepTopic = "own_step_topic";

 private:
  struct State {
    ConsumerAnswer answer;
    Stamp lost_at = kNoStamp;
  };
  std::map<std::string, State> consumers_;
  std::vector<int> stages_;
  std::map<std::string, std::uint64_t> received_;
};

// Wall-clock guard of one wait of the barrier. Time is passed in (seconds of a steady clock), so
// the tests need no clock; time while suspended (the navigator's pause) does not count.
class StepWatchdog {
 public:
  explicit StepWatchdog(double timeout_s) : timeout_(timeout_s) {}
  void setTimeout(double timeout_s) { timeout_ = timeout_s; }
  double timeout() const { return timeout_; }
  // A new wait begins at `now`.
  void arm(double now);
  void suspend(double now);
  void resume(double now);
  bool suspended() const { return suspended_; }
  // Seconds waited so far, not counting suspended time.
  double waited(double now) const;
  // True once more than the timeout has been waited; a timeout <= 0 never expires.
  bool expired(double now) const { return timeout_ > 0 && waited(now) > timeout_; }

 private:
  double timeout_;
  double start_ = 0.0, suspended_at_ = 0.0, suspended_total_ = 0.0;
  bool suspended_ = false;
};

// The steps at which something periodic is due (the planner's control cycle, grid_slam's /map), decided
// from the step stamps alone: due at the first step, then at the first step at or after each multiple
// of the period (counted from time 0, so cycles of equal period fall on the same steps), without drift.
// Deterministic for a given sequence of steps, whatever the wall clock does. Integer nanoseconds, so
// "at or after" is exact.
class PeriodicSchedule {
 public:
  // Throws std::invalid_argument unless period_s > 0.
  explicit PeriodicSchedule(double period_s);
  bool due(Stamp t);
  Stamp next() const { return next_; }

 private:
  Stamp period_;
  Stamp next_ = 0;
  bool started_ = false;
};

}  // namespace lockstep
}  // namespace stage_like_sim
