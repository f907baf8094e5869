#include "stage_like_sim/slam/likelihood_field.h"

#include <algorithm>
#include <cmath>

namespace stage_like_sim {
namespace slam {

void LikelihoodField::build(const LogOddsGrid& grid, const CellIndex& lo, const CellIndex& hi, double sigma,
                            float occupied_log_odds) {
  lo_ = lo;
  width_ = std::max(0, hi.x - lo.x + 1);
  height_ = std::max(0, hi.y - lo.y + 1);
  resolution_ = grid.resolution();
  pooled_k_ = 0;
  field_.assign(static_cast<std::size_t>(width_) * height_, 0.0f);
  occupied_cells_ = 0;
  if (width_ == 0 || height_ == 0) return;

  // Stamp a truncated Gaussian around every occupied cell, keeping the maximum
  // (= the value of the nearest one). Walls are thin, so this costs
  // O(occupied cells * kernel) and stays well below a full distance transform.
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma / resolution_)));
  const int side = 2 * radius + 1;
  std::vector<float> kernel(static_cast<std::size_t>(side) * side);
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const double d2 = (dx * dx + dy * dy) * resolution_ * resolution_;
      kernel[static_cast<std::size_t>(dy + radius) * side + dx + radius] =
          d2 > 9.0 * sigma * sigma ? 0.0f : static_cast<float>(std::exp(-d2 / (2.0 * sigma * sigma)));
    }

  for (int y = lo.y - radius; y <= hi.y + radius; ++y) {
    for (int x = lo.x - radius; x <= hi.x + radius; ++x) {
      const CellIndex c{x, y};
      if (!grid.inStorage(c) || grid.logOdds(c) <= occupied_log_odds) continue;
      ++occupied_cells_;
      const int y0 = std::max(y - radius, lo.y), y1 = std::min(y + radius, hi.y);
      const int x0 = std::max(x - radius, lo.x), x1 = std::min(x + radius, hi.x);
      for (int yy = y0; yy <= y1; ++yy) {
        float* row = &field_[static_cast<std::size_t>(yy - lo.y) * width_];
        const float* krow = &kernel[static_cast<std::size_t>(yy - y + radius) * side];
        for (int xx = x0; xx <= x1; ++xx) row[xx - lo.x] = std::max(row[xx - lo.x], krow[xx - x + radius]);
      }
    }
  }
}

double LikelihoodField::interpolate(double x, double y) const {
  const double gx = x / resolution_ - 0.5, gy = y / resolution_ - 0.5;
  const int x0 = static_cast<int>(std::floor(gx)), y0 = static_cast<int>(std::floor(gy));
  const double fx = gx - x0, fy = gy - y0;
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
         fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

void LikelihoodField::buildMaxPooled(int k) {
  pooled_k_ = std::max(1, k);
  pooled_ = field_;
  if (pooled_k_ == 1 || field_.empty()) return;
  // Separable sliding maximum: rows first, then columns.
  scratch_.assign(field_.size(), 0.0f);
  for (int y = 0; y < height_; ++y) {
    const float* src = &field_[static_cast<std::size_t>(y) * width_];
    float* dst = &scratch_[static_cast<std::size_t>(y) * width_];
    for (int x = 0; x < width_; ++x) {
      float m = 0.0f;
      for (int i = x; i < std::min(width_, x + pooled_k_); ++i) m = std::max(m, src[i]);
      dst[x] = m;
    }
  }
  for (int y = 0; y < height_; ++y) {
    float* dst = &pooled_[static_cast<std::size_t>(y) * width_];
    for (int x = 0; x < width_; ++x) {
      float m = 0.0f;
      for (int j = y; j < std::min(height_, y + pooled_k_); ++j)
        m = std::max(m, scratch_[static_cast<std::size_t>(j) * width_ + x]);
      dst[x] = m;
    }
  }
}

}  // namespace slam
}  // namespace stage_like_sim
