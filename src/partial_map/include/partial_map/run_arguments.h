// The run's arguments a user types on the launch line (strategy, α, time limit), checked before the
// navigator starts, so a typo ends the launch with one clear line instead of a run that falls back
// or never ends (doc/interfaces.md, "Command line and files").
#pragma once

#include <string>

namespace partial_map {

// Empty when the arguments are usable; otherwise one line saying which one is wrong and what is allowed.
std::string checkRunArguments(const std::string& strategy, double alpha, double time_limit);

}  // namespace partial_map
