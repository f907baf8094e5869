// The interface every exploration strategy implements (thesis §4.2.4 evaluateFrontiers): score the
// current frontiers; the best utility is chosen (§4.2.5). New strategies only implement evaluate().
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "partial_map/frontier_detection.h"
#include "partial_map/grid_map.h"
#include "partial_map/path_distance.h"

namespace partial_map {

struct FrontierEvaluation {
  int frontier_id = 0;
  double gain = 0.0;       // i [m^2]
  double distance = -1.0;  // path length L/d [m]; negative when not computed
  double utility = 0.0;    // higher is better
  bool evaluated = false;  // false: not a candidate for this strategy (never chosen)
};

// The distance criterion d of Eq. 4.1. Thesis §4.2.4 uses the Euclidean distance (cheaper, "a good
// approximation"); the path length through the known free space is the default here, since it is what
// the robot actually drives. Reachability always comes from the path field.
enum class DistanceMetric { kPath, kEuclidean };

struct StrategyContext {
  const GridMap& grid;
  Cell robot;
  const std::vector<Frontier>& frontiers;
  const PathDistanceField& distances;
  DistanceMetric metric = DistanceMetric::kPath;
  double gain_floor = 0.0;  // m^2, the floor of Eq. 4.3's normalisation (utility.h normalizedGains)
};

struct StrategyResult {
  std::vector<FrontierEvaluation> evaluations;  // one per frontier, same order
  bool early_stop = false;         // the strategy ends the exploration (status EARLY_STOP)
  // The §4.4 early-stop rule held on this request's layout (layoutEarlyStopHolds), whether or not the
  // strategy acts on it: `layout` only reports it, so a *with L* run shows when ES would have fired.
  bool layout_early_stop = false;
  bool fallback = false;           // the layout could not be used (layout gain or nbv_es's stop decision)
  std::string fallback_reason;
  bool layout_called = false;
  double layout_latency_s = -1.0;  // negative when the layout service was not called
};

class ExplorationStrategy {
 public:
  virtual ~ExplorationStrategy() = default;
  virtual std::string name() const = 0;
  virtual StrategyResult evaluate(const StrategyContext& ctx) = 0;
};

// Helper shared by the strategies: distance of every candidate by ctx.metric (unreachable -> not evaluated).
std::vector<FrontierEvaluation> initialEvaluations(const StrategyContext& ctx);

}  // namespace partial_map
