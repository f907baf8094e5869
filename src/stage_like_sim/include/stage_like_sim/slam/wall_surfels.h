// Sub-cell wall geometry: the first and second moments of the laser endpoints
// that fell in each cell, i.e. a small 2-D Gaussian per wall cell (the cell
// model of NDT, Biber & Strasser 2003). Its mean locates the wall inside the cell
// and its smallest principal axis is the wall normal, which lets the scan matcher
// refine a pose beyond the grid resolution (point-to-line alignment) where an
// occupancy or likelihood grid is flat inside a cell. Stored sparsely: only cells
// that ever received a return have an entry. Each surfel also remembers from which
// side its wall was seen (the mean direction from the endpoints back to the
// sensor), so the matcher does not pair a return from one face of a thin wall
// with the surfel of the other face.
#pragma once

#include <cstdint>
#include <unordered_map>

#include "stage_like_sim/slam/log_odds_grid.h"

namespace stage_like_sim {
namespace slam {

struct Surfel {
  double mean_x = 0.0;  // map frame [m]
  double mean_y = 0.0;
  double normal_x = 0.0;  // unit normal of the wall, pointing to the side it was seen from
  double normal_y = 0.0;
  double view_x = 0.0;    // mean unit direction from the endpoints to the sensor
  double view_y = 0.0;
  bool linear = false;    // the endpoints spread along a line (a wall), not a blob or corner
  int hits = 0;
};

class WallSurfels {
 public:
  explicit WallSurfels(double resolution) : resolution_(resolution) {}

  // An endpoint at (x, y) seen from a sensor at (sensor_x, sensor_y).
  void addHit(double x, double y, double sensor_x, double sensor_y);
  // The cell's surfel; false when it has fewer than min_hits endpoints.
  bool surfel(const CellIndex& c, Surfel* out, int min_hits = 2) const;
  // The surfel of the endpoints in the 3 x 3 cells around c whose walls were seen from the side of
  // (from_x, from_y): a line fit over 0.3 m of wall that does not depend on where the cell
  // boundaries fall. A wall along a cell boundary splits its endpoints between two rows of
  // cells, and each row's own surfel then sits a little off the wall on its side.
  bool blockSurfel(const CellIndex& c, double from_x, double from_y, Surfel* out, int min_hits = 3) const;
  std::size_t cells() const { return moments_.size(); }

 private:
  struct Moments {
    double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;  // relative to the cell corner
    double svx = 0.0, svy = 0.0;  // sum of unit directions to the sensor
  };
  // Mean, normal and line test of moments taken relative to the corner of cell c.
  bool toSurfel(const Moments& m, const CellIndex& c, Surfel* out) const;
  static std::uint64_t key(const CellIndex& c) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x)) << 32) | static_cast<std::uint32_t>(c.y);
  }

  double resolution_;
  std::unordered_map<std::uint64_t, Moments> moments_;
};

}  // namespace slam
}  // namespace stage_like_sim
