#include "partial_map/strategies/nearest_frontier_strategy.h"

namespace partial_map {

StrategyResult NearestFrontierStrategy::evaluate(const StrategyContext& ctx) {
  StrategyResult r;
  r.evaluations = initialEvaluations(ctx);
  for (std::size_t k = 0; k < r.evaluations.size(); ++k) {
    FrontierEvaluation& e = r.evaluations[k];
    e.gain = ctx.frontiers[k].cells.size() * ctx.grid.resolution();  // logged only: frontier length [m]
    if (e.evaluated) e.utility = -e.distance;
  }
  return r;
}

}  // namespace partial_map
