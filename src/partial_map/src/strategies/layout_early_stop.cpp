#include "partial_map/strategies/layout_early_stop.h"

namespace partial_map {

LayoutPrediction consultLayout(LayoutOracle* oracle, const StrategyContext& ctx, StrategyResult* r) {
  const LayoutPrediction pred = oracle ? oracle->predict(ctx.grid, ctx.frontiers) : LayoutPrediction{};
  r->layout_called = pred.latency_s >= 0.0;
  r->layout_latency_s = pred.latency_s;
  if (!pred.ok) {
    r->fallback = true;
    r->fallback_reason = oracle ? "layout service failed: " + pred.error : "no layout service configured";
  }
  return pred;
}

bool openFrontierOutsideLayout(const StrategyContext& ctx, const LayoutPrediction& pred, double min_length_m) {
  if (min_length_m <= 0.0) return false;
  const double res = ctx.grid.resolution();
  for (const Frontier& f : ctx.frontiers)
    if (!pred.gains.count(f.id) && static_cast<double>(f.cells.size()) * res >= min_length_m) return true;
  return false;
}

bool layoutEarlyStopHolds(const StrategyContext& ctx, const LayoutPrediction& pred, double open_frontier_length) {
  return pred.ok && pred.early_stop && !openFrontierOutsideLayout(ctx, pred, open_frontier_length);
}

}  // namespace partial_map
