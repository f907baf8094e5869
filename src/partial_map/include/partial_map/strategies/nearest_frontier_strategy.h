// `nearest`: the frontier whose candidate has the shortest path (Yamauchi 1997, thesis §2.3.1).
#pragma once
#include "partial_map/strategies/exploration_strategy.h"

namespace partial_map {

class NearestFrontierStrategy : public ExplorationStrategy {
 public:
  std::string name() const override { return "nearest"; }
  StrategyResult evaluate(const StrategyContext& ctx) override;
};

}  // namespace partial_map
