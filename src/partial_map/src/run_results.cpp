#include "partial_map/run_results.h"

#include <cerrno>
#include <fstream>
#include <sys/stat.h>

namespace partial_map {

namespace {
bool makeDirs(const std::string& path) {
  for (std::size_t pos = 1; pos != std::string::npos;) {
    pos = path.find('/', pos + 1);
    const std::string part = path.substr(0, pos);
    if (mkdir(part.c_str(), 0755) != 0 && errno != EEXIST) return false;
  }
  return true;
}
}  // namespace

bool writeRunResults(const std::string& dir, const RunSummary& summary, const ExplorationRecord& record,
                     const DecisionLog* decisions) {
  return makeDirs(dir) && writeSummaryJson(dir + "/summary.json", summary, record) &&
         record.writeTimeseriesCsv(dir + "/timeseries.csv") && writeGoalsCsv(dir + "/goals.csv", record) &&
         (!decisions || decisions->write(dir + "/decisions.jsonl"));
}

bool RunResultsAppender::append(const ExplorationRecord& record) {
  if (dir_.empty() || failed_) return !failed_;
  const auto& samples = record.samples();
  const auto& goals = record.goals();
  if (started_ && samples.size() == samples_ && goals.size() == goals_) return true;
  const auto mode = started_ ? std::ios::app : std::ios::trunc;
  if (!started_ && !makeDirs(dir_)) return !(failed_ = true);
  std::ofstream ts(dir_ + "/timeseries.csv", std::ios::out | mode);
  std::ofstream gs(dir_ + "/goals.csv", std::ios::out | mode);
  if (!started_) {
    ts << kTimeseriesCsvHeader << '\n';
    gs << kGoalsCsvHeader << '\n';
    started_ = true;
  }
  for (; samples_ < samples.size(); ++samples_) writeTimeseriesRow(ts, samples[samples_]);
  for (; goals_ < goals.size(); ++goals_) writeGoalRow(gs, goals[goals_]);
  ts.flush();
  gs.flush();
  failed_ = !ts || !gs;
  return !failed_;
}

void RunResultsAppender::written(const ExplorationRecord& record) {
  started_ = true;
  samples_ = record.samples().size();
  goals_ = record.goals().size();
}

}  // namespace partial_map
