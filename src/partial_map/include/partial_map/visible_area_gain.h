// Next-Best-View information gain (thesis §2.3.1, [13]; SPEC §4 item 4): the unknown area visible
// within laser range from n positions sampled around a candidate, by ray casting on the current map.
#pragma once
#include <vector>

#include "partial_map/grid_map.h"

namespace partial_map {

struct VisibleAreaParams {
  double range = 10.0;        // laser range [m]
  int num_rays = 0;           // rays per position; 0 = enough to hit every cell at full range
  int num_samples = 5;        // n: the candidate itself plus n-1 positions on a circle around it
  double sample_radius = 0.5; // radius of that circle [m]
  int num_threads = 1;        // candidates scored in parallel (the gains do not depend on it)
};

// The candidate, then n-1 positions evenly spaced on the circle, keeping only free cells.
std::vector<Cell> sampleViewPositions(const GridMap& grid, const Cell& candidate, const VisibleAreaParams& p);

class VisibleAreaGain {
 public:
  explicit VisibleAreaGain(const VisibleAreaParams& params) : params_(params) {}
  // Area [m^2] of the distinct unknown cells hit by the rays cast from every sampled position.
  // Rays stop at occupied cells and pass through unknown ones (optimistic, as in [13]).
  double operator()(const GridMap& grid, const Cell& candidate);

 private:
  void castRay(const GridMap& grid, const Cell& from, double angle, int* count);
  VisibleAreaParams params_;
  std::vector<unsigned> stamp_;  // per-cell mark of the current evaluation (avoids clearing the grid)
  unsigned generation_ = 0;
};

}  // namespace partial_map
