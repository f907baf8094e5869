// Felzenszwalb-Huttenlocher squared Euclidean distance transform: one 1-D pass
// along rows, a cache-friendly blocked transpose, the same pass again, and a
// transpose back (large grids would thrash the cache with strided column passes).
#include "stage_like_sim/world/distance_transform.h"

#include <algorithm>

namespace stage_like_sim {
namespace {

constexpr float kInf = 1e20f;

// Lower envelope of parabolas: d[q] = min_p (q - p)^2 + f[p] (the paper's Algorithm 1).
void edt1d(const float* f, int n, float* d, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -1e30;
  z[1] = 1e30;
  for (int q = 1; q < n; ++q) {
    const double fq = static_cast<double>(f[q]) + double(q) * q;
    double s = (fq - (static_cast<double>(f[v[k]]) + double(v[k]) * v[k])) / (2.0 * (q - v[k]));
    while (s <= z[k]) {
      --k;
      s = (fq - (static_cast<double>(f[v[k]]) + double(v[k]) * v[k])) / (2.0 * (q - v[k]));
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = 1e30;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = double(q - v[k]) * (q - v[k]) + f[v[k]];
    d[q] = static_cast<float>(std::min(dq, double(kInf)));
  }
}

// out (w x h) = transpose of in (h x w), in 64 x 64 tiles.
void transpose(const std::vector<float>& in, int w, int h, std::vector<float>& out) {
  constexpr int B = 64;
  for (int y0 = 0; y0 < h; y0 += B)
    for (int x0 = 0; x0 < w; x0 += B)
      for (int y = y0; y < std::min(h, y0 + B); ++y)
        for (int x = x0; x < std::min(w, x0 + B); ++x)
          out[static_cast<size_t>(x) * h + y] = in[static_cast<size_t>(y) * w + x];
}

void rowsPass(std::vector<float>& a, int w, int h) {
  std::vector<float> row(w);
  std::vector<int> v(w + 1);
  std::vector<double> z(w + 2);
  for (int y = 0; y < h; ++y) {
    float* r = &a[static_cast<size_t>(y) * w];
    std::copy(r, r + w, row.begin());
    edt1d(row.data(), w, r, v.data(), z.data());
  }
}

}  // namespace

std::vector<float> squaredDistanceTransform(const std::vector<uint8_t>& seeds, int width, int height) {
  std::vector<float> a(seeds.size()), t(seeds.size());
  for (size_t i = 0; i < seeds.size(); ++i) a[i] = seeds[i] ? 0.0f : kInf;
  rowsPass(a, width, height);         // along x
  transpose(a, width, height, t);     // t is height-wide, width rows
  rowsPass(t, height, width);         // along y
  transpose(t, height, width, a);
  return a;
}

}  // namespace stage_like_sim
