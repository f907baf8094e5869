#include "partial_map/run_results.h"

#include <cerrno>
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

}  // namespace partial_map
