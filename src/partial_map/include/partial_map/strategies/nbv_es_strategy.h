// `nbv_es`: exactly the `nbv` goals (*without L*), with the layout service consulted on every request
// only for the early stop of thesis §4.4 (same rule and open-frontier guard as `layout_es`). It
// separates the stopping rule from the gain: nbv vs nbv_es measures what ES alone is worth.
#pragma once
#include <memory>

#include "partial_map/strategies/exploration_strategy.h"
#include "partial_map/strategies/layout_oracle.h"
#include "partial_map/strategies/nbv_strategy.h"

namespace partial_map {

class NbvEsStrategy : public ExplorationStrategy {
 public:
  NbvEsStrategy(double alpha, std::shared_ptr<LayoutOracle> oracle, const VisibleAreaParams& view)
      : oracle_(std::move(oracle)), nbv_(alpha, view) {}
  std::string name() const override { return "nbv_es"; }
  // The nbv evaluations; early_stop when the layout's rule holds. When the oracle fails there is no
  // early stop and the request is a fallback (with its reason).
  StrategyResult evaluate(const StrategyContext& ctx) override;
  // As LayoutStrategy::setOpenFrontierGuard.
  void setOpenFrontierGuard(double min_length_m) { open_frontier_length_ = min_length_m; }

 private:
  std::shared_ptr<LayoutOracle> oracle_;
  NbvStrategy nbv_;
  double open_frontier_length_ = 0.0;
};

}  // namespace partial_map
