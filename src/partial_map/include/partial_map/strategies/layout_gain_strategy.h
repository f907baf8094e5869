// Two layout-aware strategies beyond the thesis (doc/exploration_node.md "Strategies"):
// `layout_gain` adds the predicted unexplored area of a frontier's partial room to the nbv gain of every
// frontier, instead of restricting the choice to F' (§4.2.3) as `layout` does; `layout_room_first`
// finishes the partial room the robot is in before it scores the rest as `layout_gain` does.
#pragma once
#include <memory>
#include <vector>

#include "partial_map/strategies/exploration_strategy.h"
#include "partial_map/strategies/layout_oracle.h"
#include "partial_map/strategies/nbv_strategy.h"
#include "partial_map/utility.h"

namespace partial_map {

// Even-odd rule on the exterior ring (no closing point); a point on the ring may go either way.
bool pointInPolygon(const std::vector<Point2>& ring, const Point2& p);

// The frontiers that lead into `room`: its tied frontier, and every frontier with at least half of its
// cells inside the room's polygon (a room with several openings has several). Indices into frontiers.
std::vector<std::size_t> frontiersOfRoom(const GridMap& grid, const std::vector<Frontier>& frontiers,
                                         const LayoutRoom& room);

class LayoutGainStrategy : public ExplorationStrategy {
 public:
  // `scoring` with `alpha` (weighted sum) or `lambda` (exponential discount, 1/m) turns gain and distance
  // into the utility.
  LayoutGainStrategy(double alpha, bool room_first, std::shared_ptr<LayoutOracle> oracle, const VisibleAreaParams& view,
                     GainScoring scoring = GainScoring::kWeightedSum, double lambda = 0.2)
      : alpha_(alpha), lambda_(lambda), scoring_(scoring), room_first_(room_first), oracle_(std::move(oracle)),
        nbv_(alpha, view) {}
  std::string name() const override { return room_first_ ? "layout_room_first" : "layout_gain"; }
  // layout_gain: every reachable frontier is evaluated, gain = its nbv visible area + the predicted
  // unexplored area of the partial room the analyzer tied it to (one frontier per room, §4.2.3, so a
  // room counts once), utility the weighted sum of Eq. 4.1 (or gain * exp(-lambda * L)).
  // Fallbacks are scored as `nbv` in either case, so a fallback is the thesis's without-L decision.
  // layout_room_first: while a reachable frontier leads into the robot's partial room (or, with the
  // robot in no room polygon, into the partial room whose tied frontier is nearest), only those are
  // evaluated, by the same utility with their visible area (the room's area is common to all of
  // them); otherwise as layout_gain.
  // Both fall back to the nbv scoring, like `layout`, when the oracle fails or no reachable frontier
  // is tied to a partial room (fallback = true with its reason). They never stop early, but report
  // the §4.4 rule as `layout` does.
  StrategyResult evaluate(const StrategyContext& ctx) override;
  // As LayoutStrategy::setOpenFrontierGuard (only for the reported rule).
  void setOpenFrontierGuard(double min_length_m) { open_frontier_length_ = min_length_m; }

 private:
  // Restricts r->evaluations to the frontiers of the room to finish, scored with `visible`; false
  // (nothing changed) when there is no such room.
  bool restrictToCurrentRoom(const StrategyContext& ctx, const LayoutPrediction& pred,
                             const std::vector<double>& visible, StrategyResult* r) const;

  // The utility of every evaluated entry, from its gain and distance (maxima of Eq. 4.2-4.3 over them).
  void score(double gain_floor, std::vector<FrontierEvaluation>* evals) const;

  double alpha_;
  double lambda_;
  GainScoring scoring_;
  bool room_first_;
  double open_frontier_length_ = 0.0;
  std::shared_ptr<LayoutOracle> oracle_;
  NbvStrategy nbv_;
};

}  // namespace partial_map
