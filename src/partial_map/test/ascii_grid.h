// Hand-made grids for the tests: '#' occupied, '.' free, '?' unknown; the first text row is the
// top of the map (largest y), as it would be drawn.
#pragma once
#include <string>
#include <vector>

#include "partial_map/grid_map.h"

inline partial_map::GridMap asciiGrid(const std::vector<std::string>& rows, double resolution = 0.1) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  std::vector<int8_t> data(static_cast<std::size_t>(w) * h);
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) {
      const char c = rows[r][x];
      data[static_cast<std::size_t>(h - 1 - r) * w + x] = c == '#' ? 100 : (c == '?' ? -1 : 0);
    }
  return partial_map::GridMap(w, h, resolution, 0.0, 0.0, data);
}
// Cell at text column `col`, text row `row`.
inline partial_map::Cell at(const std::vector<std::string>& rows, int col, int row) {
  return {col, static_cast<int>(rows.size()) - 1 - row};
}
