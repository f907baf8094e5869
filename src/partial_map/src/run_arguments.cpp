#include "partial_map/run_arguments.h"

#include <cmath>
#include <sstream>

#include "partial_map/strategies/strategy_factory.h"

namespace partial_map {

std::string checkRunArguments(const std::string& strategy, double alpha, double time_limit) {
  std::ostringstream e;
  bool known = false;
  for (const auto& name : strategyNames()) known = known || name == strategy;
  if (!known) {
    e << "unknown strategy '" << strategy << "' (known:";
    for (const auto& name : strategyNames()) e << " " << name;
    e << ")";
    return e.str();
  }
  // α weighs distance against gain in Eq. 4.1 (doc/thesis_choices.md item 1): outside [0, 1] one
  // criterion would count negatively.
  if (!std::isfinite(alpha) || alpha < 0.0 || alpha > 1.0) {
    e << "alpha must be in [0, 1], got " << alpha;
    return e.str();
  }
  if (!std::isfinite(time_limit) || time_limit < 0.0) {
    e << "time_limit must be >= 0 simulated seconds (0 = none), got " << time_limit;
    return e.str();
  }
  return "";
}

}  // namespace partial_map
