// Toolchain fixture logic: the centroid of the unknown cells of an occupancy grid.
// Small on purpose; it only gives the toolchain rostest an answer that can be wrong.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace integration_tests {

struct CellCentroid {
  bool found = false;  // false when the grid has no unknown cell
  double col = 0.0;    // mean column index of the unknown cells
  double row = 0.0;    // mean row index
};

CellCentroid unknownCentroid(const std::vector<int8_t>& data, int width, int height);

}  // namespace integration_tests
