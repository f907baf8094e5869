#include "partial_map/exploration_metrics.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace partial_map {

ExploredAreaMeter::ExploredAreaMeter(const GridMap& reachable, const Pose2& start) {
  const double c = std::cos(start.yaw), s = std::sin(start.yaw);
  for (std::size_t i = 0; i < reachable.size(); ++i) {
    if (reachable.data()[i] != 0) continue;
    const Point2 w = reachable.cellCenter(reachable.cellOf(i));
    const double dx = w.x - start.x, dy = w.y - start.y;
    points_.push_back({c * dx + s * dy, -s * dx + c * dy});
  }
}

double ExploredAreaMeter::exploredPct(const GridMap& map) const {
  if (points_.empty() || map.empty()) return 0.0;
  std::size_t known = 0;
  Cell cell;
  for (const Point2& p : points_)
    if (map.worldToCell(p.x, p.y, &cell) && !map.isUnknown(cell.x, cell.y)) ++known;
  return 100.0 * static_cast<double>(known) / static_cast<double>(points_.size());
}

void DistanceMeter::update(double x, double y) {
  if (has_last_) {
    const double step = std::hypot(x - lx_, y - ly_);
    if (step < 1e-3) return;  // keep the last point, so slow motion still adds up
    distance_ += step;
  }
  lx_ = x;
  ly_ = y;
  has_last_ = true;
}

LatencyStats latencyStats(std::vector<double> v) {
  LatencyStats out;
  if (v.empty()) return out;
  std::sort(v.begin(), v.end());
  auto rank = [&](double q) {
    const std::size_t k = static_cast<std::size_t>(std::ceil(q * v.size()));
    return 1000.0 * v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
  };
  out.p50_ms = rank(0.50);
  out.p95_ms = rank(0.95);
  out.max_ms = 1000.0 * v.back();
  return out;
}

void ExplorationRecord::addSample(const TimeseriesSample& s) { samples_.push_back(s); }

std::optional<double> ExplorationRecord::timeToPct(double pct) const {
  for (const TimeseriesSample& s : samples_)
    if (s.explored_pct >= pct) return s.sim_time_s;
  return std::nullopt;
}

unsigned ExplorationRecord::goalsWithOutcome(const std::string& outcome) const {
  return static_cast<unsigned>(
      std::count_if(goals_.begin(), goals_.end(), [&](const GoalRecord& g) { return g.outcome == outcome; }));
}

const char* const kTimeseriesCsvHeader = "sim_time_s,distance_m,explored_pct,goals_selected,goals_failed";

void writeTimeseriesRow(std::ostream& f, const TimeseriesSample& s) {
  f << std::fixed << std::setprecision(3) << s.sim_time_s << ',' << s.distance_m << ',' << std::setprecision(4)
    << s.explored_pct << ',' << s.goals_selected << ',' << s.goals_failed << '\n';
}

bool ExplorationRecord::writeTimeseriesCsv(const std::string& path) const {
  std::ofstream f(path);
  if (!f) return false;
  f << kTimeseriesCsvHeader << '\n';
  for (const TimeseriesSample& s : samples_) writeTimeseriesRow(f, s);
  return static_cast<bool>(f);
}

namespace {
std::string jsonString(const std::string& s) {
  std::ostringstream o;
  o << '"';
  for (char c : s) {
    if (c == '"' || c == '\\') o << '\\' << c;
    else if (static_cast<unsigned char>(c) < 0x20) o << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c);
    else o << c;
  }
  o << '"';
  return o.str();
}
std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream o;
  o << std::setprecision(10) << v;
  return o.str();
}
std::string jsonOptional(const std::optional<double>& v) { return v ? jsonNumber(*v) : "null"; }
// {reason: count} objects (frontiers_dropped, fallbacks_by_reason); {} when nothing was counted.
std::string jsonCounts(const std::map<std::string, unsigned>& counts) {
  std::string out;
  for (const auto& [reason, count] : counts)
    out += (out.empty() ? "" : ", ") + jsonString(reason) + ": " + std::to_string(count);
  return "{" + out + "}";
}
// RFC 4180: planner texts contain commas ("goal (x, y) is ...").
std::string csvQuoted(const std::string& text) {
  if (text.empty()) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return out + "\"";
}
}  // namespace

std::string summaryJson(const RunSummary& s, const ExplorationRecord& record) {
  const LatencyStats lat = latencyStats(record.layoutLatencies());
  const double ratio = s.goals_selected > 0 ? static_cast<double>(s.goals_failed) / s.goals_selected : 0.0;
  std::ostringstream o;
  o << "{\n"
    << "  \"world\": " << jsonString(s.world) << ",\n"
    << "  \"strategy\": " << jsonString(s.strategy) << ",\n"
    << "  \"alpha\": " << jsonNumber(s.alpha) << ",\n"
    << "  \"seed\": " << s.seed << ",\n"
    << "  \"termination\": " << jsonString(s.termination) << ",\n"
    << "  \"sim_time_s\": " << jsonNumber(s.sim_time_s) << ",\n"
    << "  \"distance_m\": " << jsonNumber(s.distance_m) << ",\n"
    << "  \"explored_pct\": " << jsonNumber(s.explored_pct) << ",\n"
    << "  \"goals_selected\": " << s.goals_selected << ",\n"
    << "  \"goals_failed\": " << s.goals_failed << ",\n"
    << "  \"goal_failure_ratio\": " << jsonNumber(ratio) << ",\n"
    << "  \"time_to_pct\": {\"90\": " << jsonOptional(record.timeToPct(90.0))
    << ", \"95\": " << jsonOptional(record.timeToPct(95.0)) << ", \"99\": " << jsonOptional(record.timeToPct(99.0))
    << "},\n"
    << "  \"layout_calls\": " << s.layout_calls << ",\n"
    << "  \"layout_latency_ms\": {\"p50\": " << jsonOptional(lat.p50_ms) << ", \"p95\": " << jsonOptional(lat.p95_ms)
    << ", \"max\": " << jsonOptional(lat.max_ms) << "},\n"
    << "  \"fallbacks\": " << s.fallbacks << ",\n"
    << "  \"wall_time_s\": " << jsonNumber(s.wall_time_s) << ",\n"
    << "  \"goals_repeated\": " << s.goals_repeated << ",\n"
    << "  \"next_goal_failures\": " << s.next_goal_failures << ",\n"
    << "  \"goals_preempted\": " << record.goalsWithOutcome("preempted") << ",\n"
    << "  \"goals_succeeded\": " << record.goalsWithOutcome("succeeded") << ",\n"
    << "  \"layout_early_stop_first\": ";
  if (const auto& m = record.layoutEarlyStopFirst()) {
    o << "{\"sim_time_s\": " << jsonNumber(m->sim_time_s) << ", \"distance_m\": " << jsonNumber(m->distance_m)
      << ", \"explored_pct\": " << jsonNumber(m->explored_pct) << "}";
  } else {
    o << "null";
  }
  o << ",\n  \"lockstep\": ";
  if (s.lockstep)
    o << "{\"scans_dropped\": " << s.scans_dropped << ", \"watchdog_timeouts\": " << s.lockstep_timeouts << "}";
  else
    o << "null";
  o << ",\n  \"localization\": ";
  if (s.localization) {
    const LocalizationErrorSummary& l = *s.localization;
    o << "{\"samples\": " << l.samples << ", \"mean_error_m\": " << jsonNumber(l.mean_m)
      << ", \"rms_error_m\": " << jsonNumber(l.rms_m) << ", \"max_error_m\": " << jsonNumber(l.max_m)
      << ", \"final_error_m\": " << jsonNumber(l.final_m) << ", \"max_yaw_error_rad\": " << jsonNumber(l.max_yaw_rad)
      << "}";
  } else {
    o << "null";
  }
  o << ",\n  \"map_alignment\": ";
  if (s.map_alignment) {
    const MapAlignment& a = *s.map_alignment;
    o << "{\"occupied_cells\": " << a.occupied_cells << ", \"within_1_cell\": " << jsonNumber(a.within_1_cell)
      << ", \"within_2_cells\": " << jsonNumber(a.within_2_cells) << "}";
  } else {
    o << "null";
  }
  o << ",\n  \"frontiers_dropped\": " << jsonCounts(s.frontiers_dropped);
  o << ",\n  \"fallbacks_by_reason\": " << jsonCounts(s.fallbacks_by_reason);
  o << ",\n  \"return_to_start\": ";
  if (s.return_to_start) {
    const ReturnToStart& r = *s.return_to_start;
    o << "{\"reached\": " << (r.reached ? "true" : "false") << ", \"distance_m\": "
      << (r.distance_m < 0 ? std::string("null") : jsonNumber(r.distance_m)) << ", \"sim_time_s\": " << jsonNumber(r.sim_time_s)
      << "}";
  } else {
    o << "null";
  }
  o << "\n}\n";
  return o.str();
}

bool writeSummaryJson(const std::string& path, const RunSummary& s, const ExplorationRecord& record) {
  std::ofstream f(path);
  if (!f) return false;
  f << summaryJson(s, record);
  return static_cast<bool>(f);
}

const char* const kGoalsCsvHeader =
    "sim_time_s,x,y,outcome,reason,chosen_sim_time_s,chosen_explored_pct,frontier_cells,frontier_size_m,"
    "straight_distance_m,path_distance_m,gain,unknown_cells,unknown_pocket_cells,frontier_clearance_m,"
    "footprint_reachable,visible_unknown_m2";

namespace {
// Empty for "not known" (-1), so a reader tells a measured 0 from a missing value.
std::string csvNumber(double v, int precision) {
  if (v < 0 || !std::isfinite(v)) return "";
  std::ostringstream o;
  o << std::fixed << std::setprecision(precision) << v;
  return o.str();
}
}  // namespace

void writeGoalRow(std::ostream& f, const GoalRecord& g) {
  f << std::fixed << std::setprecision(3);
  f << g.sim_time_s << ',' << g.x << ',' << g.y << ',' << g.outcome << ',' << csvQuoted(g.reason);
  const GoalChoice c = g.choice.value_or(GoalChoice{});
  f << ',' << csvNumber(c.sim_time_s, 3) << ',' << csvNumber(c.explored_pct, 4) << ',' << csvNumber(c.frontier_cells, 0)
    << ',' << csvNumber(c.frontier_size_m, 2) << ',' << csvNumber(c.straight_distance_m, 3) << ','
    << csvNumber(c.path_distance_m, 3) << ',' << csvNumber(c.gain, 3) << ',' << csvNumber(c.unknown_cells, 0) << ','
    << csvNumber(c.unknown_pocket_cells, 0) << ',' << csvNumber(c.clearance_m, 3) << ','
    << csvNumber(c.footprint_reachable, 0) << ',' << csvNumber(c.visible_unknown_m2, 2) << '\n';
}

bool writeGoalsCsv(const std::string& path, const ExplorationRecord& record) {
  std::ofstream f(path);
  if (!f) return false;
  f << kGoalsCsvHeader << '\n';
  for (const GoalRecord& g : record.goals()) writeGoalRow(f, g);
  return static_cast<bool>(f);
}

}  // namespace partial_map
