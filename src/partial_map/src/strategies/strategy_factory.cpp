#include "partial_map/strategies/strategy_factory.h"

#include "partial_map/strategies/layout_gain_strategy.h"
#include "partial_map/strategies/layout_strategy.h"
#include "partial_map/strategies/nbv_es_strategy.h"
#include "partial_map/strategies/nbv_exp_strategy.h"
#include "partial_map/strategies/nbv_strategy.h"
#include "partial_map/strategies/nearest_frontier_strategy.h"

namespace partial_map {

const std::vector<std::string>& strategyNames() {
  static const std::vector<std::string> names{"nearest", "nbv", "nbv_exp", "layout", "layout_es", "nbv_es",
                                                "layout_gain", "layout_room_first"};
  return names;
}

bool strategyUsesLayout(const std::string& name) {
  return name == "layout" || name == "layout_es" || name == "nbv_es" || name == "layout_gain" ||
         name == "layout_room_first";
}

std::unique_ptr<ExplorationStrategy> makeStrategy(const std::string& name, const StrategyParams& p,
                                                  std::shared_ptr<LayoutOracle> oracle) {
  if (name == "nearest") return std::make_unique<NearestFrontierStrategy>();
  if (name == "nbv") return std::make_unique<NbvStrategy>(p.alpha, p.view);
  if (name == "nbv_exp") return std::make_unique<NbvExpStrategy>(p.nbv_exp_lambda, p.view);
  // The guard applies to every strategy that consults the layout, so the rule `layout` reports is the
  // one layout_es / nbv_es would have stopped on (§4.4).
  if (name == "layout" || name == "layout_es") {
    auto s = std::make_unique<LayoutStrategy>(p.alpha, name == "layout_es", std::move(oracle), p.view);
    s->setOpenFrontierGuard(p.es_open_frontier_length);
    return s;
  }
  if (name == "nbv_es") {
    auto s = std::make_unique<NbvEsStrategy>(p.alpha, std::move(oracle), p.view);
    s->setOpenFrontierGuard(p.es_open_frontier_length);
    return s;
  }
  if (name == "layout_gain" || name == "layout_room_first") {
    auto s = std::make_unique<LayoutGainStrategy>(p.alpha, name == "layout_room_first", std::move(oracle), p.view,
                                                  p.layout_scoring, p.nbv_exp_lambda);
    s->setOpenFrontierGuard(p.es_open_frontier_length);
    return s;
  }
  return nullptr;
}

}  // namespace partial_map
