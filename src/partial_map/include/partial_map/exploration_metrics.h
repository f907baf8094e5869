// Measurements of thesis §6.1.2 / doc/interfaces.md, Measurements and the result files of doc/interfaces.md.
#pragma once
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "partial_map/grid_map.h"
#include "partial_map/localization_error.h"

namespace partial_map {

// Explored area %: the free cells of the ground truth reachable from the start that are known
// (not -1) in the SLAM map. The ground truth is in the world frame; the map frame starts at the
// robot's start pose, so each reachable cell centre p_w maps to R(-yaw) (p_w - start).
class ExploredAreaMeter {
 public:
  // `reachable`: world-frame grid, 0 = reachable free (other values ignored).
  ExploredAreaMeter(const GridMap& reachable, const Pose2& start_in_world);
  std::size_t reachableCells() const { return points_.size(); }
  double exploredPct(const GridMap& map) const;

 private:
  std::vector<Point2> points_;  // reachable cell centres in the map frame
};

// How well the final map's walls lie on the true walls (summary.json "map_alignment"), as the simulator
// measures it (explore_msgs/MeasureMapAlignment; the rule is stage_like_sim's slam_evaluation/map_alignment.h).
struct MapAlignment {
  std::size_t occupied_cells = 0;
  double within_1_cell = 0.0;   // fraction of occupied map cells within one map cell of a true wall
  double within_2_cells = 0.0;
};

// Ground-truth path length, ignoring sub-millimetre jitter.
class DistanceMeter {
 public:
  void update(double x, double y);
  double distance() const { return distance_; }

 private:
  bool has_last_ = false;
  double lx_ = 0.0, ly_ = 0.0, distance_ = 0.0;
};

struct TimeseriesSample {
  double sim_time_s, distance_m, explored_pct;
  unsigned goals_selected, goals_failed;
};

// How a goal was chosen: the moment and its frontier (goals.csv columns after the SPEC ones; -1 /
// empty when the response carried no frontier properties).
struct GoalChoice {
  double sim_time_s = -1, explored_pct = -1;
  int frontier_cells = -1;
  double frontier_size_m = -1, straight_distance_m = -1, path_distance_m = -1, gain = -1;
  int unknown_cells = -1, unknown_pocket_cells = -1;
  double clearance_m = -1;
  int footprint_reachable = -1;  // 1 / 0, -1 unknown
  double visible_unknown_m2 = -1;
};

struct GoalRecord {
  double sim_time_s;
  double x, y;
  std::string outcome;  // succeeded | failed | preempted
  std::string reason = "";  // why a goal failed: the planner's status text, or the navigator's timeout
  std::optional<GoalChoice> choice = std::nullopt;
};

// goals.csv header: the SPEC columns users parse, then the GoalChoice columns.
extern const char* const kGoalsCsvHeader;
extern const char* const kTimeseriesCsvHeader;
// One line of timeseries.csv / goals.csv (the whole files and RunResultsAppender write the same).
void writeTimeseriesRow(std::ostream& f, const TimeseriesSample& s);
void writeGoalRow(std::ostream& f, const GoalRecord& g);

// Where a run stood at one moment (simulated s, ground-truth path length, explored %).
struct RunMoment {
  double sim_time_s = 0, distance_m = 0, explored_pct = 0;
};

struct LatencyStats {
  std::optional<double> p50_ms, p95_ms, max_ms;
};
// Nearest-rank percentiles of the layout-call latencies.
LatencyStats latencyStats(std::vector<double> latencies_s);

class ExplorationRecord {
 public:
  void addSample(const TimeseriesSample& s);
  void addGoal(const GoalRecord& g) { goals_.push_back(g); }
  void addLayoutLatency(double s) { layout_latencies_s_.push_back(s); }
  // A goal request at which the layout's early-stop rule held (§4.4); only the first is kept, so a
  // *with L* run tells when layout_es would have stopped (thesis Fig. 6.40).
  void addLayoutEarlyStop(const RunMoment& m) {
    if (!layout_early_stop_first_) layout_early_stop_first_ = m;
  }
  const std::optional<RunMoment>& layoutEarlyStopFirst() const { return layout_early_stop_first_; }
  // Goals recorded with this outcome (succeeded | failed | preempted), as goals.csv lists them.
  unsigned goalsWithOutcome(const std::string& outcome) const;
  // First sim time at which explored_pct reached pct, if it did.
  std::optional<double> timeToPct(double pct) const;
  const std::vector<TimeseriesSample>& samples() const { return samples_; }
  const std::vector<GoalRecord>& goals() const { return goals_; }
  const std::vector<double>& layoutLatencies() const { return layout_latencies_s_; }

  // timeseries.csv with the doc/interfaces.md columns.
  bool writeTimeseriesCsv(const std::string& path) const;

 private:
  std::vector<TimeseriesSample> samples_;
  std::vector<GoalRecord> goals_;
  std::vector<double> layout_latencies_s_;
  std::optional<RunMoment> layout_early_stop_first_;
};

// ~return_to_start: the drive back to the start pose after the exploration ended.
struct ReturnToStart {
  bool reached = false;     // move_base reported the start reached
  double distance_m = -1;   // robot to the start pose when it ended (map frame); -1 unknown
  double sim_time_s = 0;    // when it ended, simulated s since the start
};

struct RunSummary {
  std::string world, strategy, termination;
  double alpha = 0.5;
  long seed = 0;
  double sim_time_s = 0, distance_m = 0, explored_pct = 0, wall_time_s = 0;
  unsigned goals_selected = 0, goals_failed = 0, layout_calls = 0, fallbacks = 0;
  unsigned goals_repeated = 0;  // reached goals blacklisted as reached again (extension key)
  // next_goal calls that failed (the exploration node died or erred), answered after it came back
  // or not (extension key; doc/navigator.md "Failure behaviour").
  unsigned next_goal_failures = 0;
  // SLAM pose error against ground truth (an extension key of summary.json; null without ground truth).
  std::optional<LocalizationErrorSummary> localization;
  // The final map's walls against the true walls (extension key "map_alignment").
  std::optional<MapAlignment> map_alignment;
  // Lockstep (sync:=true, doc/interfaces.md; extension key "lockstep", null without it): scans the simulator
  // published that grid_slam never got, and watchdog expiries; with either above 0 the run is not
  // reproducible.
  bool lockstep = false;
  long long scans_dropped = 0;
  unsigned lockstep_timeouts = 0;
  // Frontiers the exploration node's frontier rules dropped, by reason, summed over the goal
  // requests (extension key "frontiers_dropped"; a frontier dropped at five requests counts five).
  std::map<std::string, unsigned> frontiers_dropped;
  // `fallbacks` by fallbackReasonKey (goal_answer.h; extension key "fallbacks_by_reason"): the counts
  // add up to `fallbacks`, so a run whose layout often failed shows why.
  std::map<std::string, unsigned> fallbacks_by_reason;
  // Extension key "return_to_start": null unless ~return_to_start drove back.
  std::optional<ReturnToStart> return_to_start;
};

// summary.json with the doc/interfaces.md keys plus "goals_repeated", "goals_preempted", "goals_succeeded",
// "layout_early_stop_first", "lockstep", "localization", "map_alignment", "frontiers_dropped",
// "fallbacks_by_reason" and "return_to_start"; goals.csv beside it lists every goal, its
// outcome and, for failures, the reason.
std::string summaryJson(const RunSummary& s, const ExplorationRecord& record);
bool writeSummaryJson(const std::string& path, const RunSummary& s, const ExplorationRecord& record);
bool writeGoalsCsv(const std::string& path, const ExplorationRecord& record);

}  // namespace partial_map
