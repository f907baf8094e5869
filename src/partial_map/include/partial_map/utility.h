// Multi-criteria utility, thesis §4.2.4 Eq. 4.1-4.3 as resolved by doc/thesis_choices.md items 1–2.
#pragma once
#include <vector>

namespace partial_map {

// d~ = (d_max - d) / d_max (Eq. 4.2) with d_max the maximum over the given candidates;
// 1 for every candidate when d_max is 0.
std::vector<double> normalizedDistances(const std::vector<double>& d);
// i~ = i / i_max (Eq. 4.3); 0 for every candidate when i_max is 0.
std::vector<double> normalizedGains(const std::vector<double>& i);
// u = alpha * d~ + (1 - alpha) * i~ (weighted sum: the printed product makes alpha meaningless).
std::vector<double> weightedUtility(const std::vector<double>& d, const std::vector<double>& i, double alpha);

}  // namespace partial_map
