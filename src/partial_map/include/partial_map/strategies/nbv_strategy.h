// `nbv` (*without L*, doc/thesis_choices.md item 4): gain = visible unknown area, utility alpha*d~ + (1-alpha)*i~.
#pragma once
#include "partial_map/strategies/exploration_strategy.h"
#include "partial_map/visible_area_gain.h"

namespace partial_map {

class NbvStrategy : public ExplorationStrategy {
 public:
  NbvStrategy(double alpha, const VisibleAreaParams& view) : alpha_(alpha), view_(view), gain_(view) {}
  std::string name() const override { return "nbv"; }
  StrategyResult evaluate(const StrategyContext& ctx) override;
  // Gains of the evaluated frontiers, then the weighted utility (also the layout strategy's fallback).
  void scoreWithVisibleArea(const StrategyContext& ctx, std::vector<FrontierEvaluation>* evals);

 private:
  double alpha_;
  VisibleAreaParams view_;
  VisibleAreaGain gain_;  // the calling thread's scratch; the other threads get their own
};

}  // namespace partial_map
