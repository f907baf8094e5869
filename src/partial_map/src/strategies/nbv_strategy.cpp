#include "partial_map/strategies/nbv_strategy.h"

#include "partial_map/utility.h"

namespace partial_map {

void NbvStrategy::scoreWithVisibleArea(const StrategyContext& ctx, std::vector<FrontierEvaluation>* evals) {
  std::vector<double> d, i;
  std::vector<std::size_t> which;
  for (std::size_t k = 0; k < evals->size(); ++k) {
    FrontierEvaluation& e = (*evals)[k];
    if (!e.evaluated) continue;
    e.gain = gain_(ctx.grid, ctx.frontiers[k].candidate);
    d.push_back(e.distance);
    i.push_back(e.gain);
    which.push_back(k);
  }
  const std::vector<double> u = weightedUtility(d, i, alpha_);
  for (std::size_t k = 0; k < which.size(); ++k) (*evals)[which[k]].utility = u[k];
}

StrategyResult NbvStrategy::evaluate(const StrategyContext& ctx) {
  StrategyResult r;
  r.evaluations = initialEvaluations(ctx);
  scoreWithVisibleArea(ctx, &r.evaluations);
  return r;
}

}  // namespace partial_map
