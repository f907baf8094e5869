#include "partial_map/strategies/strategy_factory.h"

#include "partial_map/strategies/layout_strategy.h"
#include "partial_map/strategies/nbv_exp_strategy.h"
#include "partial_map/strategies/nbv_strategy.h"
#include "partial_map/strategies/nearest_frontier_strategy.h"

namespace partial_map {

const std::vector<std::string>& strategyNames() {
  static const std::vector<std::string> names{"nearest", "nbv", "nbv_exp", "layout", "layout_es"};
  return names;
}

std::unique_ptr<ExplorationStrategy> makeStrategy(const std::string& name, const StrategyParams& p,
                                                  std::shared_ptr<LayoutOracle> oracle) {
  if (name == "nearest") return std::make_unique<NearestFrontierStrategy>();
  if (name == "nbv") return std::make_unique<NbvStrategy>(p.alpha, p.view);
  if (name == "nbv_exp") return std::make_unique<NbvExpStrategy>(p.nbv_exp_lambda, p.view);
  if (name == "layout") return std::make_unique<LayoutStrategy>(p.alpha, false, std::move(oracle), p.view);
  if (name == "layout_es") {
    auto es = std::make_unique<LayoutStrategy>(p.alpha, true, std::move(oracle), p.view);
    es->setOpenFrontierGuard(p.es_open_frontier_length);
    return es;
  }
  return nullptr;
}

}  // namespace partial_map
