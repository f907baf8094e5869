// Felzenszwalb-Huttenlocher squared Euclidean distance transform (two 1-D passes).
#include "stage_like_sim/world/distance_transform.h"

#include <algorithm>

namespace stage_like_sim {
namespace {

constexpr float kInf = 1e20f;

// Lower envelope of parabolas: d[q] = min_p (q - p)^2 + f[p] (the paper's Algorithm 1).
void edt1d(const float* f, int n, int stride, float* d, std::vector<int>& v, std::vector<double>& z) {
  auto fv = [&](int p) { return static_cast<double>(f[static_cast<size_t>(p) * stride]); };
  int k = 0;
  v[0] = 0;
  z[0] = -1e30;
  z[1] = 1e30;
  for (int q = 1; q < n; ++q) {
    double s = ((fv(q) + double(q) * q) - (fv(v[k]) + double(v[k]) * v[k])) / (2.0 * (q - v[k]));
    while (s <= z[k]) {
      --k;
      s = ((fv(q) + double(q) * q) - (fv(v[k]) + double(v[k]) * v[k])) / (2.0 * (q - v[k]));
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = 1e30;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = double(q - v[k]) * (q - v[k]) + fv(v[k]);
    d[static_cast<size_t>(q) * stride] = static_cast<float>(std::min(dq, double(kInf)));
  }
}

}  // namespace

std::vector<float> squaredDistanceTransform(const std::vector<uint8_t>& seeds, int width, int height) {
  std::vector<float> f(seeds.size()), d(seeds.size());
  for (size_t i = 0; i < seeds.size(); ++i) f[i] = seeds[i] ? 0.0f : kInf;
  const int n = std::max(width, height);
  std::vector<int> v(n + 1);
  std::vector<double> z(n + 2);
  for (int x = 0; x < width; ++x) edt1d(&f[x], height, width, &d[x], v, z);  // columns
  for (int y = 0; y < height; ++y) {
    std::copy(&d[static_cast<size_t>(y) * width], &d[static_cast<size_t>(y) * width] + width, &f[static_cast<size_t>(y) * width]);
    edt1d(&f[static_cast<size_t>(y) * width], width, 1, &d[static_cast<size_t>(y) * width], v, z);  // rows
  }
  return d;
}

}  // namespace stage_like_sim
