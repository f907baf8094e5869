#include "partial_map/strategies/exploration_strategy.h"

#include <cmath>

namespace partial_map {

std::vector<FrontierEvaluation> initialEvaluations(const StrategyContext& ctx) {
  std::vector<FrontierEvaluation> evals;
  evals.reserve(ctx.frontiers.size());
  for (const Frontier& f : ctx.frontiers) {
    FrontierEvaluation e;
    e.frontier_id = f.id;
    const double d = ctx.distances.distanceTo(f.candidate);
    e.evaluated = std::isfinite(d);
    e.distance = e.evaluated ? d : -1.0;
    evals.push_back(e);
  }
  return evals;
}

}  // namespace partial_map
