// Multi-criteria utility, thesis §4.2.4 Eq. 4.1-4.3 as resolved by doc/thesis_choices.md items 1–2.
#pragma once
#include <cmath>
#include <vector>

namespace partial_map {

// The two ways a gain and a distance become a utility in this package: Eq. 4.1's weighted sum of the
// normalised criteria (the thesis's), or the gain discounted by exp(-lambda * distance) (`nbv_exp`,
// the exponential form of the thesis's related work; doc/exploration_node.md "Strategies").
enum class GainScoring { kWeightedSum, kExponential };

// d~ = (d_max - d) / d_max (Eq. 4.2) with d_max the maximum over the given candidates;
// 1 for every candidate when d_max is 0.
std::vector<double> normalizedDistances(const std::vector<double>& d);
// i~ = i / max(i_max, floor) (Eq. 4.3 with floor 0); 0 for every candidate when that is 0. With a
// floor, gains that are all small stay small: Eq. 4.3 alone scales the best of a few 1 m^2 pockets to 1,
// as if it were a room, and the weighted sum then crosses the building for it (doc/exploration_node.md
// `~gain_normalization_floor`).
std::vector<double> normalizedGains(const std::vector<double>& i, double floor = 0.0);
// u = alpha * d~ + (1 - alpha) * i~ (weighted sum: the printed product makes alpha meaningless).
std::vector<double> weightedUtility(const std::vector<double>& d, const std::vector<double>& i, double alpha,
                                    double gain_floor = 0.0);
// u = A * exp(-lambda * L) (Eq. 2.9, `nbv_exp`; lambda in 1/m, L the distance).
inline double exponentialUtility(double gain, double distance, double lambda) {
  return gain * std::exp(-lambda * distance);
}

}  // namespace partial_map
