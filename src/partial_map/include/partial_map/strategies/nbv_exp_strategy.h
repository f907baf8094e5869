// `nbv_exp`: the original Next-Best-View score A * exp(-lambda * L) of González-Baños and Latombe
// [13] (thesis §2.3.1), A the visible unknown area, L the path length.
#pragma once
#include "partial_map/strategies/exploration_strategy.h"
#include "partial_map/visible_area_gain.h"

namespace partial_map {

class NbvExpStrategy : public ExplorationStrategy {
 public:
  NbvExpStrategy(double lambda, const VisibleAreaParams& view) : lambda_(lambda), gain_(view) {}
  std::string name() const override { return "nbv_exp"; }
  StrategyResult evaluate(const StrategyContext& ctx) override;

 private:
  double lambda_;
  VisibleAreaGain gain_;
};

}  // namespace partial_map
