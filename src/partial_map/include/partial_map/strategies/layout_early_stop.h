// The layout-service call and the early-stop rule of thesis §4.4 (doc/thesis_choices.md item 5), shared by every
// strategy that consults the layout: `layout` (reports the rule), `layout_es` and `nbv_es` (act on it).
#pragma once
#include "partial_map/strategies/exploration_strategy.h"
#include "partial_map/strategies/layout_oracle.h"

namespace partial_map {

// Calls the oracle (none configured counts as a failure) and records the call in *r: layout_called,
// layout_latency_s, and on failure fallback with its reason (doc/thesis_choices.md item 3: every fallback is logged).
LayoutPrediction consultLayout(LayoutOracle* oracle, const StrategyContext& ctx, StrategyResult* r);

// A reachable frontier at least min_length_m long that the layout ties to no partial room (an opening
// the layout does not describe); always false for min_length_m <= 0.
bool openFrontierOutsideLayout(const StrategyContext& ctx, const LayoutPrediction& pred, double min_length_m);

// §4.4: the analyzer's early_stop (every partial room's external area below the threshold). That also
// holds vacuously when the layout has no partial room while doorways into unseen rooms are still open,
// so with open_frontier_length > 0 it is vetoed while openFrontierOutsideLayout. False when !pred.ok.
bool layoutEarlyStopHolds(const StrategyContext& ctx, const LayoutPrediction& pred, double open_frontier_length);

}  // namespace partial_map
