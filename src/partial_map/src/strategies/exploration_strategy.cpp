#include "partial_map/strategies/exploration_strategy.h"

#include <cmath>

namespace partial_map {

std::vector<FrontierEvaluation> initialEvaluations(const StrategyContext& ctx) {
  std::vector<FrontierEvaluation> evals;
  evals.reserve(ctx.frontiers.size());
  for (const Frontier& f : ctx.frontiers) {
    FrontierEvaluation e;
    e.frontier_id = f.id;
    const double path = ctx.distances.distanceTo(f.candidate);
    e.evaluated = std::isfinite(path);
    double d = path;
    if (e.evaluated && ctx.metric == DistanceMetric::kEuclidean) {
      const Point2 a = ctx.grid.cellCenter(ctx.robot), b = ctx.grid.cellCenter(f.candidate);
      d = std::hypot(b.x - a.x, b.y - a.y);
    }
    e.distance = e.evaluated ? d : -1.0;
    evals.push_back(e);
  }
  return evals;
}

}  // namespace partial_map
