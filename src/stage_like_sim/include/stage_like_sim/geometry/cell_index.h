// Integer index of a grid cell: cell (i, j) covers [i*res, (i+1)*res) x [j*res, (j+1)*res) relative
// to its grid's origin.
#pragma once

namespace stage_like_sim {

struct CellIndex {
  int x = 0;
  int y = 0;
};

inline bool operator==(const CellIndex& a, const CellIndex& b) { return a.x == b.x && a.y == b.y; }

}  // namespace stage_like_sim
