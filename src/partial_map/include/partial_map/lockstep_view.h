// The navigator's side of the lockstep handshake (doc/interfaces.md; stage_like_sim README "Lockstep"), without
// ROS: what the earlier stages of a step announced (grid_slam's newest /map, the planner's goal
// counts), read from the step message the simulator passes them on with, and what the navigator may
// conclude from them. The navigator handles a step only after the planner has, so "the planner has
// finished my goal" is decided from the planner's own count for this step, never from whenever the
// action result happens to arrive: the same step for every run, whatever the machine's load.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace partial_map {

class LockstepView {
 public:
  // One consumer's answer as the step message carries it (keys and values of equal length).
  void add(const std::string& consumer, const std::vector<std::string>& keys, const std::vector<std::uint64_t>& values);
  // The largest value announced under `key` by any consumer, or `fallback` when none announced it.
  std::uint64_t max(const std::string& key, std::uint64_t fallback = 0) const;
  bool has(const std::string& key) const;
  // The `sent`-th goal sent to move_base (1-based) has reached a terminal state at the planner.
  bool goalFinished(std::uint64_t sent) const;
  // Some consumer reported scans that never reached grid_slam.
  std::uint64_t scansDropped() const { return max("scans_dropped"); }

 private:
  std::map<std::string, std::map<std::string, std::uint64_t>> values_;
};

// Which steps of the simulator a lockstep consumer handles: the ones addressed to it, once each,
// in order (a latched message seen again, or an older one, is skipped).
class LockstepStepFilter {
 public:
  explicit LockstepStepFilter(std::string name) : name_(std::move(name)) {}
  bool accept(std::int64_t stamp_ns, const std::vector<std::string>& consumers);
  void answered(std::int64_t stamp_ns) { last_ = stamp_ns; }
  std::int64_t last() const { return last_; }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::int64_t last_ = -1;
};

}  // namespace partial_map
