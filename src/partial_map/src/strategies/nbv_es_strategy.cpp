#include "partial_map/strategies/nbv_es_strategy.h"

#include "partial_map/strategies/layout_early_stop.h"

namespace partial_map {

StrategyResult NbvEsStrategy::evaluate(const StrategyContext& ctx) {
  StrategyResult r = nbv_.evaluate(ctx);  // the goal is nbv's whatever the layout says
  const LayoutPrediction pred = consultLayout(oracle_.get(), ctx, &r);
  r.layout_early_stop = layoutEarlyStopHolds(ctx, pred, open_frontier_length_);  // false when !pred.ok
  r.early_stop = r.layout_early_stop;
  return r;
}

}  // namespace partial_map
