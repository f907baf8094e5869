#include "partial_map/decision_log.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace partial_map {

namespace {
std::string num(double v, int precision = 3) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream o;
  o << std::fixed << std::setprecision(precision) << v;
  return o.str();
}
std::string str(const std::string& s) {
  std::ostringstream o;
  o << '"';
  for (char c : s) {
    if (c == '"' || c == '\\') o << '\\' << c;
    else if (static_cast<unsigned char>(c) < 0x20) o << ' ';
    else o << c;
  }
  o << '"';
  return o.str();
}
std::string point(const Point2& p) { return "[" + num(p.x) + ", " + num(p.y) + "]"; }
}  // namespace

std::vector<std::string> asciiCrop(const GridMap& grid, const Cell& centre, int half,
                                   const std::vector<std::pair<Cell, char>>& marks) {
  std::vector<std::string> rows;
  for (int y = centre.y + half; y >= centre.y - half; --y) {
    std::string row;
    for (int x = centre.x - half; x <= centre.x + half; ++x) {
      char ch = ' ';
      if (grid.inBounds(x, y)) ch = grid.isUnknown(x, y) ? '?' : (grid.isOccupied(x, y) ? '#' : '.');
      row += ch;
    }
    rows.push_back(row);
  }
  for (const auto& [c, ch] : marks) {
    const int col = c.x - (centre.x - half), row = (centre.y + half) - c.y;
    if (col >= 0 && row >= 0 && col <= 2 * half && row <= 2 * half) rows[row][col] = ch;
  }
  return rows;
}

void DecisionLog::add(const GoalRequestEntry& e) {
  std::ostringstream o;
  o << "{\"type\": \"goal_request\", \"sim_time_s\": " << num(e.sim_time_s) << ", \"explored_pct\": "
    << num(e.explored_pct, 4) << ", \"robot\": " << point(e.robot) << ", \"status\": " << str(e.status)
    << ", \"action\": " << str(e.action) << ", \"chosen_frontier_id\": " << e.chosen_frontier_id
    << ", \"goal\": " << point(e.goal) << ", \"frontiers\": [";
  for (std::size_t k = 0; k < e.frontiers.size(); ++k) {
    const LoggedFrontier& f = e.frontiers[k];
    const FrontierProperties& p = f.properties;
    o << (k ? ", " : "") << "{\"id\": " << p.frontier_id << ", \"cells\": " << p.cells
      << ", \"size_m\": " << num(p.size_m) << ", \"candidate\": " << point(f.candidate)
      << ", \"straight_m\": " << num(p.straight_distance_m) << ", \"path_m\": " << num(p.path_distance_m)
      << ", \"unknown_cells\": " << p.unknown_cells << ", \"pocket_cells\": " << p.unknown_pocket_cells
      << ", \"clearance_m\": " << num(p.clearance_m) << ", \"reachable\": " << (p.footprint_reachable ? "true" : "false")
      << ", \"visible_m2\": " << num(p.visible_unknown_m2, 2) << ", \"gain\": " << num(f.gain, 2)
      << ", \"utility\": " << num(f.utility, 4) << ", \"evaluated\": " << (f.evaluated ? "true" : "false")
      << ", \"dropped\": " << str(f.dropped_reason) << "}";
  }
  o << "], \"crop\": [";
  for (std::size_t k = 0; k < e.crop.size(); ++k) o << (k ? ", " : "") << str(e.crop[k]);
  o << "]}";
  lines_.push_back(o.str());
}

void DecisionLog::add(const FrontierCheckEntry& e) {
  std::ostringstream o;
  o << "{\"type\": \"frontier_check\", \"sim_time_s\": " << num(e.sim_time_s) << ", \"explored_pct\": "
    << num(e.explored_pct, 4) << ", \"frontiers\": " << e.frontiers
    << ", \"goal_to_frontier_m\": " << (e.goal_to_frontier_m < 0 ? "null" : num(e.goal_to_frontier_m))
    << ", \"action\": " << str(e.action) << "}";
  lines_.push_back(o.str());
}

bool DecisionLog::write(const std::string& path) const {
  std::ofstream f(path);
  if (!f) return false;
  for (const std::string& l : lines_) f << l << '\n';
  return static_cast<bool>(f);
}

}  // namespace partial_map
