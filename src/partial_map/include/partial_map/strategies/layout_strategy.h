// `layout` (*with L*, thesis §4.2.3-4.2.4, doc/thesis_choices.md items 1–3) and `layout_es` (plus the early stop
// of §4.4, doc/thesis_choices.md item 5).
#pragma once
#include <memory>

#include "partial_map/strategies/exploration_strategy.h"
#include "partial_map/strategies/layout_oracle.h"
#include "partial_map/strategies/nbv_strategy.h"

namespace partial_map {

class LayoutStrategy : public ExplorationStrategy {
 public:
  LayoutStrategy(double alpha, bool early_stop, std::shared_ptr<LayoutOracle> oracle, const VisibleAreaParams& view)
      : alpha_(alpha), early_stop_(early_stop), oracle_(std::move(oracle)), nbv_(alpha, view) {}
  std::string name() const override { return early_stop_ ? "layout_es" : "layout"; }
  // Only frontiers F' tied to a partial room are evaluated, with gain = that room's predicted
  // unexplored area. When the oracle fails, or F' has no reachable frontier while reachable
  // frontiers remain, every frontier is scored with the nbv gain instead (fallback = true).
  StrategyResult evaluate(const StrategyContext& ctx) override;
  // The early stop of §4.4 is meant for the small gaps left in partially seen rooms. When the
  // layout has no partial room at all, "every partial room is below the threshold" holds
  // vacuously while doorways into unseen rooms may still be open: with a length > 0 the stop is
  // vetoed while a reachable frontier of at least that length [m] is tied to no partial room
  // (layoutEarlyStopHolds). `layout` applies it too to the rule it only reports.
  void setOpenFrontierGuard(double min_length_m) { open_frontier_length_ = min_length_m; }

 private:
  double alpha_;
  bool early_stop_;
  double open_frontier_length_ = 0.0;
  std::shared_ptr<LayoutOracle> oracle_;
  NbvStrategy nbv_;
};

}  // namespace partial_map
