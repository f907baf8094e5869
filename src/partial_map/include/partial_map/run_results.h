// The result files of a run (doc/interfaces.md): summary.json, timeseries.csv, goals.csv and, with the decision
// log on, decisions.jsonl, written into `dir` (created when missing). False when one failed.
#pragma once
#include <cstddef>
#include <string>

#include "partial_map/decision_log.h"
#include "partial_map/exploration_metrics.h"

namespace partial_map {

bool writeRunResults(const std::string& dir, const RunSummary& summary, const ExplorationRecord& record,
                     const DecisionLog* decisions);

// timeseries.csv and goals.csv row by row while the run goes on, so a navigator that is killed
// leaves what it had measured up to then (the experiment runner's crashed summary is made from
// those rows). The first append starts both files afresh; writeRunResults at the end rewrites
// them whole, after which written() keeps later appends from repeating rows.
class RunResultsAppender {
 public:
  explicit RunResultsAppender(std::string dir) : dir_(std::move(dir)) {}
  // Appends the rows recorded since the last call; false when a file could not be written.
  bool append(const ExplorationRecord& record);
  void written(const ExplorationRecord& record);

 private:
  std::string dir_;
  bool started_ = false, failed_ = false;
  std::size_t samples_ = 0, goals_ = 0;
};

}  // namespace partial_map
