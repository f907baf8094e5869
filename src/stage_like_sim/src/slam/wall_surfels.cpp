#include "stage_like_sim/slam/wall_surfels.h"

#include <algorithm>
#include <cmath>

namespace stage_like_sim {
namespace slam {

namespace {
// Endpoints spread less than this across the wall than along it form a line.
constexpr double kLinearEigenRatio = 0.15;
}  // namespace

void WallSurfels::addHit(double x, double y, double sensor_x, double sensor_y) {
  const CellIndex c{static_cast<int>(std::floor(x / resolution_)), static_cast<int>(std::floor(y / resolution_))};
  const double lx = x - c.x * resolution_, ly = y - c.y * resolution_;
  Moments& m = moments_[key(c)];
  m.n += 1.0;
  m.sx += lx;
  m.sy += ly;
  m.sxx += lx * lx;
  m.sxy += lx * ly;
  m.syy += ly * ly;
  const double vx = sensor_x - x, vy = sensor_y - y, norm = std::hypot(vx, vy);
  if (norm > 1e-9) {
    m.svx += vx / norm;
    m.svy += vy / norm;
  }
}

bool WallSurfels::surfel(const CellIndex& c, Surfel* out, int min_hits) const {
  const auto it = moments_.find(key(c));
  if (it == moments_.end() || it->second.n < min_hits) return false;
  return toSurfel(it->second, c, out);
}

bool WallSurfels::blockSurfel(const CellIndex& c, double from_x, double from_y, Surfel* out, int min_hits) const {
  Moments b;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const auto it = moments_.find(key(CellIndex{c.x + dx, c.y + dy}));
      if (it == moments_.end()) continue;
      const Moments& m = it->second;
      // Only walls seen from this side (the other face of a thin wall is another surface).
      const double mx = (c.x + dx) * resolution_ + m.sx / m.n, my = (c.y + dy) * resolution_ + m.sy / m.n;
      if (m.svx * (from_x - mx) + m.svy * (from_y - my) <= 0.0) continue;
      const double ox = dx * resolution_, oy = dy * resolution_;  // this cell's corner from c's
      b.n += m.n;
      b.sxx += m.sxx + 2.0 * ox * m.sx + m.n * ox * ox;
      b.syy += m.syy + 2.0 * oy * m.sy + m.n * oy * oy;
      b.sxy += m.sxy + ox * m.sy + oy * m.sx + m.n * ox * oy;
      b.sx += m.sx + m.n * ox;
      b.sy += m.sy + m.n * oy;
      b.svx += m.svx;
      b.svy += m.svy;
    }
  if (b.n < min_hits) return false;
  return toSurfel(b, c, out);
}

bool WallSurfels::toSurfel(const Moments& m, const CellIndex& c, Surfel* out) const {
  const double mx = m.sx / m.n, my = m.sy / m.n;
  const double cxx = m.sxx / m.n - mx * mx, cxy = m.sxy / m.n - mx * my, cyy = m.syy / m.n - my * my;
  out->mean_x = c.x * resolution_ + mx;
  out->mean_y = c.y * resolution_ + my;
  out->hits = static_cast<int>(m.n);
  // Eigen-decomposition of the symmetric 2x2 covariance in closed form.
  const double tr = cxx + cyy, det = cxx * cyy - cxy * cxy;
  const double disc = std::sqrt(std::max(0.0, tr * tr / 4.0 - det));
  const double l_max = tr / 2.0 + disc, l_min = tr / 2.0 - disc;
  out->linear = l_max > 1e-8 && l_min < kLinearEigenRatio * l_max;
  // Eigenvector of l_min: (cxy, l_min - cxx), or the axis when the covariance is diagonal.
  double nx = cxy, ny = l_min - cxx;
  if (std::hypot(nx, ny) < 1e-12) {
    nx = cxx <= cyy ? 1.0 : 0.0;
    ny = cxx <= cyy ? 0.0 : 1.0;
  }
  const double norm = std::hypot(nx, ny);
  out->view_x = m.svx / m.n;
  out->view_y = m.svy / m.n;
  const double side = nx * out->view_x + ny * out->view_y < 0.0 ? -1.0 : 1.0;
  out->normal_x = side * nx / norm;
  out->normal_y = side * ny / norm;
  return true;
}

}  // namespace slam
}  // namespace stage_like_sim
