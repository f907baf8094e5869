// The result files of a run (doc/interfaces.md): summary.json, timeseries.csv, goals.csv and, with the decision
// log on, decisions.jsonl, written into `dir` (created when missing). False when one failed.
#pragma once
#include <string>

#include "partial_map/decision_log.h"
#include "partial_map/exploration_metrics.h"

namespace partial_map {

bool writeRunResults(const std::string& dir, const RunSummary& summary, const ExplorationRecord& record,
                     const DecisionLog* decisions);

}  // namespace partial_map
