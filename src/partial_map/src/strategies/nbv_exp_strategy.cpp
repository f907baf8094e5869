#include "partial_map/strategies/nbv_exp_strategy.h"

#include "partial_map/utility.h"

namespace partial_map {

StrategyResult NbvExpStrategy::evaluate(const StrategyContext& ctx) {
  StrategyResult r;
  r.evaluations = initialEvaluations(ctx);
  for (std::size_t k = 0; k < r.evaluations.size(); ++k) {
    FrontierEvaluation& e = r.evaluations[k];
    if (!e.evaluated) continue;
    e.gain = gain_(ctx.grid, ctx.frontiers[k].candidate);
    e.utility = exponentialUtility(e.gain, e.distance, lambda_);
  }
  return r;
}

}  // namespace partial_map
