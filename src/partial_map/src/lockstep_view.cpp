#include "partial_map/lockstep_view.h"

#include <algorithm>

namespace partial_map {

void LockstepView::add(const std::string& consumer, const std::vector<std::string>& keys,
                       const std::vector<std::uint64_t>& values) {
  auto& v = values_[consumer];
  for (std::size_t i = 0; i < keys.size() && i < values.size(); ++i) v[keys[i]] = values[i];
}

std::uint64_t LockstepView::max(const std::string& key, std::uint64_t fallback) const {
  bool found = false;
  std::uint64_t best = 0;
  for (const auto& c : values_) {
    const auto it = c.second.find(key);
    if (it == c.second.end()) continue;
    best = found ? std::max(best, it->second) : it->second;
    found = true;
  }
  return found ? best : fallback;
}

bool LockstepView::has(const std::string& key) const {
  for (const auto& c : values_)
    if (c.second.count(key)) return true;
  return false;
}

bool LockstepView::goalFinished(std::uint64_t sent) const {
  // Goals reach the planner and finish in the order they were sent, one active at a time.
  return sent > 0 && max("goals_received") >= sent && max("goals_finished") >= sent;
}

bool LockstepStepFilter::accept(std::int64_t stamp_ns, const std::vector<std::string>& consumers) {
  if (stamp_ns <= last_) return false;
  return std::find(consumers.begin(), consumers.end(), name_) != consumers.end();
}

}  // namespace partial_map
