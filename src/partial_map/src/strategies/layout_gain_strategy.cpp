#include "partial_map/strategies/layout_gain_strategy.h"

#include <limits>

#include "partial_map/strategies/layout_early_stop.h"
#include "partial_map/utility.h"

namespace partial_map {

void LayoutGainStrategy::score(double gain_floor, std::vector<FrontierEvaluation>* evals) const {
  if (scoring_ == GainScoring::kExponential) {
    for (FrontierEvaluation& e : *evals)
      if (e.evaluated) e.utility = exponentialUtility(e.gain, e.distance, lambda_);
    return;
  }
  // Eq. 4.1 over the evaluated entries, with the maxima of Eq. 4.2-4.3 over exactly those.
  std::vector<double> d, i;
  std::vector<std::size_t> which;
  for (std::size_t k = 0; k < evals->size(); ++k)
    if ((*evals)[k].evaluated) {
      d.push_back((*evals)[k].distance);
      i.push_back((*evals)[k].gain);
      which.push_back(k);
    }
  const std::vector<double> u = weightedUtility(d, i, alpha_, gain_floor);
  for (std::size_t k = 0; k < which.size(); ++k) (*evals)[which[k]].utility = u[k];
}

bool pointInPolygon(const std::vector<Point2>& ring, const Point2& p) {
  bool inside = false;
  for (std::size_t a = 0, b = ring.size() - 1; a < ring.size(); b = a++) {
    const Point2 &u = ring[a], &v = ring[b];
    if ((u.y > p.y) != (v.y > p.y) && p.x < (v.x - u.x) * (p.y - u.y) / (v.y - u.y) + u.x) inside = !inside;
  }
  return inside;
}

std::vector<std::size_t> frontiersOfRoom(const GridMap& grid, const std::vector<Frontier>& frontiers,
                                         const LayoutRoom& room) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < frontiers.size(); ++k) {
    const Frontier& f = frontiers[k];
    std::size_t inside = 0;
    if (f.id != room.frontier_id && room.polygon.size() >= 3)
      for (const Cell& c : f.cells) inside += pointInPolygon(room.polygon, grid.cellCenter(c)) ? 1 : 0;
    if (f.id == room.frontier_id || (!f.cells.empty() && 2 * inside >= f.cells.size())) out.push_back(k);
  }
  return out;
}

bool LayoutGainStrategy::restrictToCurrentRoom(const StrategyContext& ctx, const LayoutPrediction& pred,
                                               const std::vector<double>& visible, StrategyResult* r) const {
  auto& evals = r->evaluations;
  // Each partial room with the reachable frontiers leading into it. Without polygons (an oracle that
  // gives only gains) a tied frontier is the one known member of its room.
  std::vector<std::vector<std::size_t>> members;
  std::vector<bool> holds_robot;
  bool robot_in_a_room = false;
  const Point2 robot = ctx.grid.cellCenter(ctx.robot);
  auto reachable = [&](std::vector<std::size_t> ks) {
    std::vector<std::size_t> out;
    for (std::size_t k : ks)
      if (evals[k].evaluated) out.push_back(k);
    return out;
  };
  if (pred.rooms.empty()) {
    for (std::size_t k = 0; k < ctx.frontiers.size(); ++k)
      if (pred.gains.count(ctx.frontiers[k].id) && evals[k].evaluated) {
        members.push_back({k});
        holds_robot.push_back(false);
      }
  } else {
    for (const LayoutRoom& room : pred.rooms) {
      const bool here = room.polygon.size() >= 3 && pointInPolygon(room.polygon, robot);
      robot_in_a_room = robot_in_a_room || here;
      if (!room.partial) continue;
      members.push_back(reachable(frontiersOfRoom(ctx.grid, ctx.frontiers, room)));
      holds_robot.push_back(here);
    }
  }
  // The robot's own partial room first; a robot in no room polygon at all (a doorway, a corridor the
  // analyzer made no room of) goes on with the partial room nearest by the distance d; a robot in a
  // finished room scores every frontier (layout_gain), which picks the next room.
  auto nearestRoom = [&](bool robot_inside) {
    std::size_t focus = members.size();
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t m = 0; m < members.size(); ++m)
      if (holds_robot[m] == robot_inside)
        for (std::size_t k : members[m])
          if (evals[k].distance < best) {
            best = evals[k].distance;
            focus = m;
          }
    return focus;
  };
  std::size_t focus = nearestRoom(true);
  if (focus == members.size() && !robot_in_a_room) focus = nearestRoom(false);
  if (focus == members.size()) return false;
  std::vector<bool> keep(evals.size(), false);
  for (std::size_t k : members[focus]) keep[k] = true;
  for (std::size_t k = 0; k < evals.size(); ++k) {
    if (!keep[k]) evals[k].evaluated = false;
    // The room's predicted area is the same whichever of its frontiers is taken, so only the
    // visible area and the distance decide among them.
    evals[k].gain = visible[k];
  }
  score(ctx.gain_floor, &evals);
  return true;
}

StrategyResult LayoutGainStrategy::evaluate(const StrategyContext& ctx) {
  StrategyResult r;
  r.evaluations = initialEvaluations(ctx);
  const LayoutPrediction pred = consultLayout(oracle_.get(), ctx, &r);
  // The visible-area gains are needed in every case: they are the fallback's scores as in `layout`.
  nbv_.scoreWithVisibleArea(ctx, &r.evaluations);
  if (!pred.ok) return r;
  r.layout_early_stop = layoutEarlyStopHolds(ctx, pred, open_frontier_length_);
  std::vector<double> visible(r.evaluations.size());
  bool any_tied = false;
  for (std::size_t k = 0; k < r.evaluations.size(); ++k) {
    FrontierEvaluation& e = r.evaluations[k];
    visible[k] = e.gain;
    auto it = pred.gains.find(ctx.frontiers[k].id);
    if (it == pred.gains.end() || !e.evaluated) continue;
    // The analyzer ties one frontier per partial room (most points inside it, §4.2.3), so each room's
    // area is added once.
    e.gain += it->second;
    any_tied = true;
  }
  if (!any_tied) {
    // As `layout` (doc/thesis_choices.md item 3): no partial room to weigh, the nbv scores stand.
    r.fallback = true;
    r.fallback_reason = "no reachable frontier tied to a partial room";
    return r;
  }
  if (room_first_ && restrictToCurrentRoom(ctx, pred, visible, &r)) return r;
  score(ctx.gain_floor, &r.evaluations);
  return r;
}

}  // namespace partial_map
