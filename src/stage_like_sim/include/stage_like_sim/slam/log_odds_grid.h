// Occupancy grid in log-odds form that grows as needed: cells are addressed by
// signed integer indices (cell (i, j) covers [i*res, (i+1)*res) x [j*res, (j+1)*res)
// in the map frame), so the map can extend in any direction from the start
// pose with no fixed size cap; storage is reallocated with a margin when a
// scan reaches outside it (amortised, like a std::vector).
#pragma once

#include <cstdint>
#include <vector>

#include "stage_like_sim/geometry/cell_index.h"

namespace stage_like_sim {
namespace slam {

class LogOddsGrid {
 public:
  // resolution [m/cell]; log-odds are clamped to [clamp_min, clamp_max] so a cell
  // can change state again after the world changes (OctoMap's clamping policy).
  explicit LogOddsGrid(double resolution, float clamp_min = -2.0f, float clamp_max = 3.5f);

  double resolution() const { return resolution_; }
  CellIndex cellOf(double x, double y) const;
  // Map-frame coordinates of a cell's centre.
  void cellCenter(const CellIndex& c, double* x, double* y) const;

  // Makes storage cover the inclusive box [lo, hi]; existing cells keep their values.
  void reserve(const CellIndex& lo, const CellIndex& hi);
  bool inStorage(const CellIndex& c) const;

  // Adds delta to a cell's log-odds (clamped) and marks it observed. Grows storage if needed.
  void update(const CellIndex& c, float delta);

  bool known(const CellIndex& c) const;
  // 0 (p = 0.5) for unobserved cells and cells outside storage.
  float logOdds(const CellIndex& c) const;
  double probability(const CellIndex& c) const;

  // Bounding box of the observed cells (valid when hasKnownCells()).
  bool hasKnownCells() const { return has_known_; }
  CellIndex knownMin() const { return known_min_; }
  CellIndex knownMax() const { return known_max_; }

  // Storage window (for tests and for measuring growth).
  CellIndex storageMin() const { return origin_; }
  int storageWidth() const { return width_; }
  int storageHeight() const { return height_; }

  // Increments on every update, so publishers can skip unchanged maps.
  std::uint64_t version() const { return version_; }

 private:
  std::size_t offset(const CellIndex& c) const {
    return static_cast<std::size_t>(c.y - origin_.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x - origin_.x);
  }

  double resolution_;
  float clamp_min_;
  float clamp_max_;
  CellIndex origin_;  // index of the storage's first cell
  int width_ = 0;
  int height_ = 0;
  std::vector<float> log_odds_;
  std::vector<std::uint8_t> known_;
  bool has_known_ = false;
  CellIndex known_min_;
  CellIndex known_max_;
  std::uint64_t version_ = 0;
};

// log(p / (1 - p)).
float logOddsFromProbability(double p);
double probabilityFromLogOdds(double l);

}  // namespace slam
}  // namespace stage_like_sim
