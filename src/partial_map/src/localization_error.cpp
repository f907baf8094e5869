#include "partial_map/localization_error.h"

#include <algorithm>
#include <cmath>

namespace partial_map {

Pose2 worldToStartFrame(const Pose2& start, const Pose2& p) {
  const double c = std::cos(start.yaw), s = std::sin(start.yaw);
  const double dx = p.x - start.x, dy = p.y - start.y;
  return {c * dx + s * dy, -s * dx + c * dy, std::remainder(p.yaw - start.yaw, 2.0 * M_PI)};
}

void LocalizationErrorStats::add(const Pose2& truth, const Pose2& estimate) {
  const double e = std::hypot(estimate.x - truth.x, estimate.y - truth.y);
  ++n_;
  sum_ += e;
  sum_sq_ += e * e;
  max_ = std::max(max_, e);
  last_ = e;
  max_yaw_ = std::max(max_yaw_, std::fabs(std::remainder(estimate.yaw - truth.yaw, 2.0 * M_PI)));
}

std::optional<LocalizationErrorSummary> LocalizationErrorStats::summary() const {
  if (n_ == 0) return std::nullopt;
  LocalizationErrorSummary s;
  s.samples = n_;
  s.mean_m = sum_ / n_;
  s.rms_m = std::sqrt(sum_sq_ / n_);
  s.max_m = max_;
  s.final_m = last_;
  s.max_yaw_rad = max_yaw_;
  return s;
}

}  // namespace partial_map
