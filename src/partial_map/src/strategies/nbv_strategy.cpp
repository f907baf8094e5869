#include "partial_map/strategies/nbv_strategy.h"

#include <algorithm>
#include <atomic>
#include <thread>

#include "partial_map/utility.h"

namespace partial_map {

void NbvStrategy::scoreWithVisibleArea(const StrategyContext& ctx, std::vector<FrontierEvaluation>* evals) {
  std::vector<double> d, i;
  std::vector<std::size_t> which;
  for (std::size_t k = 0; k < evals->size(); ++k)
    if ((*evals)[k].evaluated) which.push_back(k);
  // The gains are independent ray castings on a read-only map, so they are split over threads
  // (each with its own scratch marks); in sync mode the rest of the stack is paused meanwhile.
  std::atomic<std::size_t> next{0};
  auto work = [&](VisibleAreaGain& gain) {
    for (std::size_t j; (j = next++) < which.size();)
      (*evals)[which[j]].gain = gain(ctx.grid, ctx.frontiers[which[j]].candidate);
  };
  const std::size_t helpers = std::min<std::size_t>(std::max(1, view_.num_threads), which.size()) - (which.empty() ? 0 : 1);
  std::vector<VisibleAreaGain> scratch(helpers, VisibleAreaGain(view_));
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < helpers; ++t) pool.emplace_back(work, std::ref(scratch[t]));
  work(gain_);
  for (auto& t : pool) t.join();
  for (std::size_t k : which) {
    d.push_back((*evals)[k].distance);
    i.push_back((*evals)[k].gain);
  }
  const std::vector<double> u = weightedUtility(d, i, alpha_, ctx.gain_floor);
  for (std::size_t k = 0; k < which.size(); ++k) (*evals)[which[k]].utility = u[k];
}

StrategyResult NbvStrategy::evaluate(const StrategyContext& ctx) {
  StrategyResult r;
  r.evaluations = initialEvaluations(ctx);
  scoreWithVisibleArea(ctx, &r.evaluations);
  return r;
}

}  // namespace partial_map
