#include "partial_map/utility.h"

#include <algorithm>
#include <stdexcept>

namespace partial_map {

std::vector<double> normalizedDistances(const std::vector<double>& d) {
  const double d_max = d.empty() ? 0.0 : *std::max_element(d.begin(), d.end());
  std::vector<double> out(d.size(), 1.0);
  if (d_max > 0.0)
    for (std::size_t k = 0; k < d.size(); ++k) out[k] = (d_max - d[k]) / d_max;
  return out;
}

std::vector<double> normalizedGains(const std::vector<double>& i, double floor) {
  const double i_max = std::max(i.empty() ? 0.0 : *std::max_element(i.begin(), i.end()), floor);
  std::vector<double> out(i.size(), 0.0);
  if (i_max > 0.0)
    for (std::size_t k = 0; k < i.size(); ++k) out[k] = i[k] / i_max;
  return out;
}

std::vector<double> weightedUtility(const std::vector<double>& d, const std::vector<double>& i, double alpha,
                                    double gain_floor) {
  if (d.size() != i.size()) throw std::invalid_argument("weightedUtility: d and i differ in size");
  const std::vector<double> dn = normalizedDistances(d), in = normalizedGains(i, gain_floor);
  std::vector<double> u(d.size());
  for (std::size_t k = 0; k < d.size(); ++k) u[k] = alpha * dn[k] + (1.0 - alpha) * in[k];
  return u;
}

}  // namespace partial_map
