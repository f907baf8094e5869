#include "integration_tests/unknown_centroid.h"

namespace integration_tests {

CellCentroid unknownCentroid(const std::vector<int8_t>& data, int width, int height) {
  CellCentroid c;
  if (width <= 0 || height <= 0 || data.size() != static_cast<std::size_t>(width) * height) return c;
  double sc = 0, sr = 0;
  long n = 0;
  for (int r = 0; r < height; ++r)
    for (int q = 0; q < width; ++q)
      if (data[static_cast<std::size_t>(r) * width + q] < 0) { sc += q; sr += r; ++n; }
  if (n == 0) return c;
  c.found = true;
  c.col = sc / n;
  c.row = sr / n;
  return c;
}

}  // namespace integration_tests
