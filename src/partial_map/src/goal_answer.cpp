#include "partial_map/goal_answer.h"

#include <cmath>
#include <limits>
#include <string>

namespace partial_map {

namespace {
double dist(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

const char* statusName(AnswerStatus s) {
  switch (s) {
    case AnswerStatus::kGoal: return "GOAL";
    case AnswerStatus::kEarlyStop: return "EARLY_STOP";
    case AnswerStatus::kNoFrontiers: break;
  }
  return "NO_FRONTIERS";
}
}  // namespace

std::string fallbackReasonKey(const std::string& reason) {
  auto starts = [](const std::string& text, std::size_t at, const char* prefix) {
    return text.compare(at, std::char_traits<char>::length(prefix), prefix) == 0;
  };
  // Wordings of layout_early_stop.cpp, layout_strategy.cpp and the node's layout_service_client.cpp.
  if (reason == "no layout service configured") return "no_layout_service";
  if (reason.find("no reachable frontier tied to a partial room") != std::string::npos) return "no_partial_room";
  const std::string failed = "layout service failed: ";
  if (!starts(reason, 0, failed.c_str())) return "other";
  const std::size_t at = failed.size();
  if (starts(reason, at, "no answer from ")) return "layout_timeout";
  if (starts(reason, at, "the call to ")) return "layout_call_failed";
  if (starts(reason, at, "map_analyzer refused the request")) return "layout_refused";
  if (starts(reason, at, "no map given")) return "layout_no_map";
  return "layout_failed";
}

double distanceToFrontierCells(const std::vector<AnswerFrontier>& frontiers, const Point2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& f : frontiers)
    for (const auto& c : f.cells) best = std::min(best, dist(c, p));
  return best;
}

double chosenFrontierDistance(const GoalAnswer& a) {
  double best = -1.0;
  for (const auto& f : a.frontiers) {
    if (f.id != a.chosen_frontier_id) continue;
    for (const auto& c : f.cells) {
      const double d = dist(c, a.goal.position);
      if (best < 0.0 || d < best) best = d;
    }
  }
  return best;
}

GoalChoice goalChoice(const GoalAnswer& a, const RunMoment& now) {
  GoalChoice c;
  c.sim_time_s = now.sim_time_s;
  c.explored_pct = now.explored_pct;
  c.straight_distance_m = dist(a.goal.position, a.robot);
  for (std::size_t k = 0; k < a.frontiers.size(); ++k) {
    if (a.frontiers[k].id != a.chosen_frontier_id) continue;
    c.frontier_cells = static_cast<int>(a.frontiers[k].cells.size());
    c.frontier_size_m = c.frontier_cells * a.map_resolution;  // float product, as the message's resolution
    if (k < a.gains.size()) c.gain = a.gains[k].gain;
    if (k < a.properties.size()) {
      const FrontierProperties& p = a.properties[k].properties;
      c.straight_distance_m = p.straight_distance_m;
      c.path_distance_m = p.path_distance_m;
      c.unknown_cells = p.unknown_cells;
      c.unknown_pocket_cells = p.unknown_pocket_cells;
      c.clearance_m = p.clearance_m;
      c.footprint_reachable = p.footprint_reachable ? 1 : 0;
      c.visible_unknown_m2 = p.visible_unknown_m2;
    }
  }
  return c;
}

GoalRequestEntry goalRequestEntry(const GoalAnswer& a, const GoalChoice& choice, const std::string& action) {
  GoalRequestEntry e;
  e.sim_time_s = choice.sim_time_s;
  e.explored_pct = choice.explored_pct;
  e.robot = a.robot;
  e.status = statusName(a.status);
  e.action = action;
  e.chosen_frontier_id = a.chosen_frontier_id;
  e.goal = a.goal.position;
  for (std::size_t k = 0; k < a.frontiers.size(); ++k) {
    LoggedFrontier f;
    if (k < a.properties.size()) {
      f.properties = a.properties[k].properties;
      f.dropped_reason = a.properties[k].dropped_reason;
    } else {
      f.properties.frontier_id = a.frontiers[k].id;
      f.properties.cells = static_cast<int>(a.frontiers[k].cells.size());
    }
    f.candidate = a.frontiers[k].candidate;
    if (k < a.gains.size()) {
      f.gain = a.gains[k].gain;
      f.utility = a.gains[k].utility;
      f.evaluated = a.gains[k].evaluated;
    }
    e.frontiers.push_back(f);
  }
  for (std::size_t k = 0; k < a.dropped_frontiers.size() && k < a.dropped_properties.size(); ++k) {
    LoggedFrontier f;
    f.properties = a.dropped_properties[k].properties;
    f.dropped_reason = a.dropped_properties[k].dropped_reason;
    f.candidate = a.dropped_frontiers[k].candidate;
    e.frontiers.push_back(f);
  }
  Cell centre;
  if (a.status == AnswerStatus::kGoal && a.map && a.map->worldToCell(e.goal.x, e.goal.y, &centre)) {
    const GridMap& grid = *a.map;
    std::vector<std::pair<Cell, char>> marks;
    Cell c;
    for (const auto& f : a.frontiers)
      for (const auto& p : f.cells)
        if (grid.worldToCell(p.x, p.y, &c)) marks.push_back({c, f.id == a.chosen_frontier_id ? 'F' : 'f'});
    for (const auto& f : a.dropped_frontiers)
      for (const auto& p : f.cells)
        if (grid.worldToCell(p.x, p.y, &c)) marks.push_back({c, 'd'});
    if (grid.worldToCell(e.robot.x, e.robot.y, &c)) marks.push_back({c, 'R'});
    marks.push_back({centre, 'G'});
    e.crop = asciiCrop(grid, centre, 20, marks);
  }
  return e;
}

}  // namespace partial_map
