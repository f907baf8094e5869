#include "partial_map/strategies/layout_strategy.h"

#include "partial_map/strategies/layout_early_stop.h"
#include "partial_map/utility.h"

namespace partial_map {

StrategyResult LayoutStrategy::evaluate(const StrategyContext& ctx) {
  StrategyResult r;
  r.evaluations = initialEvaluations(ctx);
  const LayoutPrediction pred = consultLayout(oracle_.get(), ctx, &r);
  if (!pred.ok) {
    nbv_.scoreWithVisibleArea(ctx, &r.evaluations);
    return r;
  }
  // §4.4; recorded for `layout` too, acted on by layout_es only (its goal is still filled in).
  r.layout_early_stop = layoutEarlyStopHolds(ctx, pred, open_frontier_length_);
  r.early_stop = early_stop_ && r.layout_early_stop;
  // F': reachable frontiers the layout service tied to a partial room (§4.2.3).
  std::vector<FrontierEvaluation> tied = r.evaluations;
  bool any_tied = false;
  for (std::size_t k = 0; k < tied.size(); ++k) {
    auto it = pred.gains.find(ctx.frontiers[k].id);
    if (it == pred.gains.end() || !tied[k].evaluated) {
      tied[k].evaluated = false;
      continue;
    }
    tied[k].gain = it->second;
    any_tied = true;
  }
  if (!any_tied) {
    // doc/thesis_choices.md item 3: F' is empty while reachable frontiers may remain, so exploration still completes.
    r.fallback = true;
    r.fallback_reason = "no reachable frontier tied to a partial room";
    nbv_.scoreWithVisibleArea(ctx, &r.evaluations);
    return r;
  }
  std::vector<double> d, i;
  std::vector<std::size_t> which;
  for (std::size_t k = 0; k < tied.size(); ++k)
    if (tied[k].evaluated) {
      d.push_back(tied[k].distance);
      i.push_back(tied[k].gain);
      which.push_back(k);
    }
  const std::vector<double> u = weightedUtility(d, i, alpha_, ctx.gain_floor);
  for (std::size_t k = 0; k < which.size(); ++k) tied[which[k]].utility = u[k];
  r.evaluations = std::move(tied);
  return r;
}

}  // namespace partial_map
