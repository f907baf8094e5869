#include "stage_like_sim/lockstep/lockstep_barrier.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace stage_like_sim {
namespace lockstep {

LockstepBarrier::LockstepBarrier(const std::map<std::string, int>& consumers) {
  std::set<int> stages;
  for (const auto& c : consumers) {
    if (c.first.empty()) throw std::invalid_argument("lockstep: a consumer needs a name");
    if (c.second < 0) throw std::invalid_argument("lockstep: consumer '" + c.first + "' has a negative stage");
    State s;
    s.answer.name = c.first;
    s.answer.stage = c.second;
    consumers_[c.first] = s;
    stages.insert(c.second);
  }
  stages_.assign(stages.begin(), stages.end());
}

std::vector<std::string> LockstepBarrier::consumersOf(int stage) const {
  std::vector<std::string> out;
  for (const auto& c : consumers_)
    if (c.second.answer.stage == stage) out.push_back(c.first);
  return out;
}

bool LockstepBarrier::done(const std::string& consumer, Stamp stamp, const Counters& counters) {
  const auto it = consumers_.find(consumer);
  if (it == consumers_.end()) return false;
  State& s = it->second;
  if (stamp < s.answer.stamp) return true;  // an older answer arriving late
  s.answer.stamp = stamp;
  s.answer.counters = counters;
  if (s.answer.lost && stamp >= s.lost_at) s.answer.lost = false;
  return true;
}

void LockstepBarrier::received(const std::string& key, std::uint64_t count) { received_[key] = count; }

std::map<std::string, std::uint64_t> LockstepBarrier::inFlight() const {
  std::map<std::string, std::uint64_t> out;
  for (const auto& r : received_) {
    std::uint64_t announced = 0;
    for (const auto& c : consumers_) {
      if (c.second.answer.lost) continue;  // a lost consumer's messages are not waited for either
      const auto v = c.second.answer.counters.find(r.first);
      if (v != c.second.answer.counters.end()) announced += v->second;
    }
    if (announced > r.second) out[r.first] = announced - r.second;
  }
  return out;
}

std::vector<std::string> LockstepBarrier::missing(int stage, Stamp stamp) const {
  std::vector<std::string> out;
  for (const auto& c : consumers_) {
    const ConsumerAnswer& a = c.second.answer;
    if (a.stage == stage && !a.lost && a.stamp < stamp) out.push_back(c.first);
  }
  return out;
}

bool LockstepBarrier::mayAdvance(Stamp stamp) const {
  for (int s : stages_)
    if (!stageDone(s, stamp)) return false;
  return inFlight().empty();
}

void LockstepBarrier::markLost(const std::vector<std::string>& names, Stamp stamp) {
  for (const std::string& n : names) {
    const auto it = consumers_.find(n);
    if (it == consumers_.end()) continue;
    it->second.answer.lost = true;
    it->second.lost_at = stamp;
  }
}

bool LockstepBarrier::lost(const std::string& name) const {
  const auto it = consumers_.find(name);
  return it != consumers_.end() && it->second.answer.lost;
}

std::vector<ConsumerAnswer> LockstepBarrier::answers() const {
  std::vector<ConsumerAnswer> out;
  for (const auto& c : consumers_) out.push_back(c.second.answer);
  return out;
}

bool LockstepBarrier::needsRelease(Stamp stamp, bool scan) const {
  if (scan) return true;
  for (const auto& c : consumers_) {
    const ConsumerAnswer& a = c.second.answer;
    if (a.lost) continue;
    const auto it = a.counters.find(kNextKey);
    if (it == a.counters.end() || it->second <= static_cast<std::uint64_t>(std::max<Stamp>(stamp, 0))) return true;
  }
  return false;
}

void StepWatchdog::arm(double now) {
  start_ = now;
  suspended_total_ = 0.0;
  if (suspended_) suspended_at_ = now;
}

void StepWatchdog::suspend(double now) {
  if (suspended_) return;
  suspended_ = true;
  suspended_at_ = now;
}

void StepWatchdog::resume(double now) {
  if (!suspended_) return;
  suspended_ = false;
  suspended_total_ += now - suspended_at_;
}

double StepWatchdog::waited(double now) const {
  const double paused = suspended_total_ + (suspended_ ? now - suspended_at_ : 0.0);
  return std::max(0.0, now - start_ - paused);
}

PeriodicSchedule::PeriodicSchedule(double period_s) {
  if (!(period_s > 0)) throw std::invalid_argument("lockstep: a schedule needs a positive period");
  period_ = static_cast<Stamp>(std::llround(period_s * 1e9));
  if (period_ <= 0) period_ = 1;
}

bool PeriodicSchedule::due(Stamp t) {
  if (started_ && t < next_) return false;
  started_ = true;
  next_ = (t / period_ + 1) * period_;  // a long gap is one due step, not a burst
  return true;
}

}  // namespace lockstep
}  // namespace stage_like_sim
