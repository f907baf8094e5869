// Likelihood field of a window of the occupancy grid (Thrun et al.,
// Probabilistic Robotics §6.4): each cell holds exp(-d^2 / 2 sigma^2), d the
// distance to the nearest occupied cell (truncated at 3 sigma), so a scan
// endpoint scores how close it falls to a mapped wall. Also the max-pooled
// version used as an upper bound by the multi-resolution matcher (Olson,
// "Real-time correlative scan matching", ICRA 2009).
#pragma once

#include <vector>

#include "stage_like_sim/slam/log_odds_grid.h"

namespace stage_like_sim {
namespace slam {

class LikelihoodField {
 public:
  // Builds the field on the inclusive cell window [lo, hi] from the grid cells whose
  // log-odds exceed occupied_log_odds (cells just outside the window count too).
  void build(const LogOddsGrid& grid, const CellIndex& lo, const CellIndex& hi, double sigma,
             float occupied_log_odds);

  // Field value of a cell, 0 outside the window.
  float at(int x, int y) const {
    const int ix = x - lo_.x, iy = y - lo_.y;
    if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_) return 0.0f;
    return field_[static_cast<std::size_t>(iy) * width_ + ix];
  }
  // Bilinear interpolation between cell centres at map coordinates [m].
  double interpolate(double x, double y) const;

  // pooled(x, y) = max of the field over the block [x, x+k) x [y, y+k).
  void buildMaxPooled(int k);
  int pooledBlock() const { return pooled_k_; }
  float pooledAt(int x, int y) const {
    const int ix = x - lo_.x, iy = y - lo_.y;
    if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_) return 0.0f;
    return pooled_[static_cast<std::size_t>(iy) * width_ + ix];
  }

  int occupiedCells() const { return occupied_cells_; }
  double resolution() const { return resolution_; }

 private:
  CellIndex lo_;
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.1;
  int occupied_cells_ = 0;
  int pooled_k_ = 0;
  std::vector<float> field_;
  std::vector<float> pooled_;
  std::vector<float> scratch_;
};

}  // namespace slam
}  // namespace stage_like_sim
