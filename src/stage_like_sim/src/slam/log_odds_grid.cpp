#include "stage_like_sim/slam/log_odds_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stage_like_sim {
namespace slam {

namespace {
// Smallest growth step [cells]: scans arrive one after another, so growing by a
// margin avoids reallocating on almost every scan near the border.
constexpr int kMinGrowthCells = 64;
}  // namespace

float logOddsFromProbability(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

double probabilityFromLogOdds(double l) { return 1.0 - 1.0 / (1.0 + std::exp(l)); }

LogOddsGrid::LogOddsGrid(double resolution, float clamp_min, float clamp_max)
    : resolution_(resolution), clamp_min_(clamp_min), clamp_max_(clamp_max) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw std::invalid_argument("LogOddsGrid: resolution must be a positive number of metres");
  if (!(clamp_min < 0.0f && clamp_max > 0.0f))
    throw std::invalid_argument("LogOddsGrid: clamping bounds must satisfy clamp_min < 0 < clamp_max");
}

CellIndex LogOddsGrid::cellOf(double x, double y) const {
  return CellIndex{static_cast<int>(std::floor(x / resolution_)),
                   static_cast<int>(std::floor(y / resolution_))};
}

void LogOddsGrid::cellCenter(const CellIndex& c, double* x, double* y) const {
  *x = (c.x + 0.5) * resolution_;
  *y = (c.y + 0.5) * resolution_;
}

bool LogOddsGrid::inStorage(const CellIndex& c) const {
  return c.x >= origin_.x && c.y >= origin_.y && c.x < origin_.x + width_ && c.y < origin_.y + height_;
}

void LogOddsGrid::reserve(const CellIndex& lo, const CellIndex& hi) {
  if (lo.x > hi.x || lo.y > hi.y) return;
  if (width_ > 0 && inStorage(lo) && inStorage(hi)) return;

  CellIndex new_lo = lo, new_hi = hi;
  if (width_ > 0) {
    // Grow only the sides that are too small, each by at least half the current size.
    const int grow_x = std::max(kMinGrowthCells, width_ / 2);
    const int grow_y = std::max(kMinGrowthCells, height_ / 2);
    const CellIndex old_hi{origin_.x + width_ - 1, origin_.y + height_ - 1};
    new_lo.x = lo.x < origin_.x ? std::min(lo.x, origin_.x - grow_x) : origin_.x;
    new_lo.y = lo.y < origin_.y ? std::min(lo.y, origin_.y - grow_y) : origin_.y;
    new_hi.x = hi.x > old_hi.x ? std::max(hi.x, old_hi.x + grow_x) : old_hi.x;
    new_hi.y = hi.y > old_hi.y ? std::max(hi.y, old_hi.y + grow_y) : old_hi.y;
  } else {
    new_lo = CellIndex{lo.x - kMinGrowthCells / 2, lo.y - kMinGrowthCells / 2};
    new_hi = CellIndex{hi.x + kMinGrowthCells / 2, hi.y + kMinGrowthCells / 2};
  }
  const long long w = static_cast<long long>(new_hi.x) - new_lo.x + 1;
  const long long h = static_cast<long long>(new_hi.y) - new_lo.y + 1;
  // Int indices bound the grid (about 2e5 km at 0.1 m), never a building.
  if (w > (1LL << 30) || h > (1LL << 30) || w * h > (1LL << 34))
    throw std::length_error("LogOddsGrid: requested extent is absurdly large (corrupt pose or scan?)");

  std::vector<float> log_odds(static_cast<std::size_t>(w * h), 0.0f);
  std::vector<std::uint8_t> known(static_cast<std::size_t>(w * h), 0);
  for (int row = 0; row < height_; ++row) {
    const std::size_t src = static_cast<std::size_t>(row) * width_;
    const std::size_t dst = static_cast<std::size_t>(origin_.y + row - new_lo.y) * w + (origin_.x - new_lo.x);
    std::copy_n(log_odds_.begin() + src, width_, log_odds.begin() + dst);
    std::copy_n(known_.begin() + src, width_, known.begin() + dst);
  }
  log_odds_.swap(log_odds);
  known_.swap(known);
  origin_ = new_lo;
  width_ = static_cast<int>(w);
  height_ = static_cast<int>(h);
}

void LogOddsGrid::update(const CellIndex& c, float delta) {
  if (!inStorage(c)) reserve(c, c);
  const std::size_t i = offset(c);
  log_odds_[i] = std::min(clamp_max_, std::max(clamp_min_, log_odds_[i] + delta));
  known_[i] = 1;
  if (!has_known_) {
    known_min_ = known_max_ = c;
    has_known_ = true;
  } else {
    known_min_.x = std::min(known_min_.x, c.x);
    known_min_.y = std::min(known_min_.y, c.y);
    known_max_.x = std::max(known_max_.x, c.x);
    known_max_.y = std::max(known_max_.y, c.y);
  }
  ++version_;
}

bool LogOddsGrid::known(const CellIndex& c) const { return inStorage(c) && known_[offset(c)] != 0; }

float LogOddsGrid::logOdds(const CellIndex& c) const { return inStorage(c) ? log_odds_[offset(c)] : 0.0f; }

double LogOddsGrid::probability(const CellIndex& c) const { return probabilityFromLogOdds(logOdds(c)); }

}  // namespace slam
}  // namespace stage_like_sim
