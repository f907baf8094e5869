// Builds a strategy from its name (the ~strategy parameter / GetNextGoal.strategy field).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "partial_map/strategies/exploration_strategy.h"
#include "partial_map/strategies/layout_oracle.h"
#include "partial_map/utility.h"
#include "partial_map/visible_area_gain.h"

namespace partial_map {

struct StrategyParams {
  double alpha = 0.5;          // criteria weight of Eq. 4.1
  double nbv_exp_lambda = 0.2; // lambda of A*exp(-lambda*L) [1/m]
  // How layout_gain and layout_room_first turn gain and distance into a utility: Eq. 4.1's weighted sum
  // with `alpha` (the thesis's form) or nbv_exp's gain * exp(-nbv_exp_lambda * L).
  GainScoring layout_scoring = GainScoring::kWeightedSum;
  VisibleAreaParams view;
  // layout_es / nbv_es (and the rule `layout` reports): no early stop while a reachable frontier at
  // least this long [m] is tied to no partial room (an opening the layout does not describe);
  // 0 = doc/thesis_choices.md item 5 as written.
  double es_open_frontier_length = 0.0;
};

const std::vector<std::string>& strategyNames();
// The strategies that call the layout service on every goal request (layout, layout_es, nbv_es,
// layout_gain, layout_room_first): the navigator waits for map_analyzer before starting them.
bool strategyUsesLayout(const std::string& name);
// nullptr for an unknown name.
std::unique_ptr<ExplorationStrategy> makeStrategy(const std::string& name, const StrategyParams& params,
                                                  std::shared_ptr<LayoutOracle> oracle);

}  // namespace partial_map
