// WorldDescription -> GridMap (see world_rasterizer.h).
#include "stage_like_sim/world/world_rasterizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stage_like_sim/world/ray_casting.h"

namespace stage_like_sim {
namespace {

constexpr double kEps = 1e-6;  // in cells: edges exactly on a cell boundary do not spill over

bool axisAligned(double yaw) { return std::fabs(std::sin(2 * yaw)) < 1e-12; }

void fillAxisRect(GridMap& g, double x0, double y0, double x1, double y1) {
  const double r = g.resolution();
  const double gx0 = (std::min(x0, x1) - g.origin().x) / r, gx1 = (std::max(x0, x1) - g.origin().x) / r;
  const double gy0 = (std::min(y0, y1) - g.origin().y) / r, gy1 = (std::max(y0, y1) - g.origin().y) / r;
  const int ix0 = std::max(0, static_cast<int>(std::floor(gx0 + kEps)));
  const int ix1 = std::min(g.width() - 1, static_cast<int>(std::ceil(gx1 - kEps)) - 1);
  const int iy0 = std::max(0, static_cast<int>(std::floor(gy0 + kEps)));
  const int iy1 = std::min(g.height() - 1, static_cast<int>(std::ceil(gy1 - kEps)) - 1);
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) g.set(ix, iy, true);
}

double cross(const Point2D& o, const Point2D& a, const Point2D& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool isConvex(const std::vector<Point2D>& p) {
  int sign = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const double c = cross(p[i], p[(i + 1) % p.size()], p[(i + 2) % p.size()]);
    if (std::fabs(c) < 1e-15) continue;
    const int s = c > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return true;
}

bool insidePolygon(const std::vector<Point2D>& p, double x, double y) {
  bool in = false;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    if ((p[i].y > y) != (p[j].y > y) && x < (p[j].x - p[i].x) * (y - p[i].y) / (p[j].y - p[i].y) + p[i].x) in = !in;
  return in;
}

}  // namespace

void rasterizePolygon(GridMap& g, const std::vector<Point2D>& poly) {
  if (poly.size() < 3) return;
  const double r = g.resolution();
  double minx = std::numeric_limits<double>::max(), miny = minx, maxx = -minx, maxy = -minx;
  for (const auto& p : poly) {
    minx = std::min(minx, p.x);
    maxx = std::max(maxx, p.x);
    miny = std::min(miny, p.y);
    maxy = std::max(maxy, p.y);
  }
  const int ix0 = std::max(0, g.cellX(minx)), ix1 = std::min(g.width() - 1, g.cellX(maxx));
  const int iy0 = std::max(0, g.cellY(miny)), iy1 = std::min(g.height() - 1, g.cellY(maxy));
  if (isConvex(poly)) {
    // Separating axes: x, y and the polygon's edge normals; overlap must exceed eps.
    std::vector<std::pair<double, double>> axes;
    for (size_t i = 0; i < poly.size(); ++i) {
      const Point2D& a = poly[i];
      const Point2D& b = poly[(i + 1) % poly.size()];
      const double nx = -(b.y - a.y), ny = b.x - a.x, n = std::hypot(nx, ny);
      if (n > 0) axes.push_back({nx / n, ny / n});
    }
    std::vector<std::pair<double, double>> ranges;
    for (const auto& ax : axes) {
      double lo = std::numeric_limits<double>::max(), hi = -lo;
      for (const auto& p : poly) {
        const double d = p.x * ax.first + p.y * ax.second;
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
      ranges.push_back({lo, hi});
    }
    const double eps = kEps * r;
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) {
        const double cx0 = g.origin().x + ix * r, cy0 = g.origin().y + iy * r;
        if (!(cx0 + r > minx + eps && cx0 < maxx - eps && cy0 + r > miny + eps && cy0 < maxy - eps)) continue;
        bool separated = false;
        for (size_t k = 0; k < axes.size() && !separated; ++k) {
          const auto& ax = axes[k];
          const double c = (cx0 + 0.5 * r) * ax.first + (cy0 + 0.5 * r) * ax.second;
          const double ext = 0.5 * r * (std::fabs(ax.first) + std::fabs(ax.second));
          separated = c + ext <= ranges[k].first + eps || c - ext >= ranges[k].second - eps;
        }
        if (!separated) g.set(ix, iy, true);
      }
    return;
  }
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      const Point2D c = g.cellCenter(ix, iy);
      if (insidePolygon(poly, c.x, c.y)) g.set(ix, iy, true);
    }
  for (size_t i = 0; i < poly.size(); ++i) {
    const Point2D& a = poly[i];
    const Point2D& b = poly[(i + 1) % poly.size()];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len <= 0) continue;
    traverseGrid(g, a.x, a.y, (b.x - a.x) / len, (b.y - a.y) / len, len, [&g](int ix, int iy, double) {
      g.set(ix, iy, true);
      return true;
    });
  }
}

GridMap rasterizeWorld(const WorldDescription& w, double res) {
  if (!(res > 0) || !std::isfinite(res)) throw WorldError(w.source, "grid resolution must be positive");
  double minx = std::numeric_limits<double>::max(), miny = minx, maxx = -minx, maxy = -minx;
  auto grow = [&](const Point2D& p) {
    minx = std::min(minx, p.x);
    maxx = std::max(maxx, p.x);
    miny = std::min(miny, p.y);
    maxy = std::max(maxy, p.y);
  };
  bool anchored = false;
  Point2D anchor;
  for (const auto& b : w.bitmaps) {
    for (const Point2D& c : {Point2D{0, 0}, Point2D{double(b.width), 0}, Point2D{0, double(b.height)},
                             Point2D{double(b.width), double(b.height)}}) {
      const Point2D p = transformPoint(b.frame, {(c.x - b.center.x) * b.scale_x, (c.y - b.center.y) * b.scale_y});
      grow(p);
    }
    if (!anchored && axisAligned(b.frame.yaw)) {
      anchored = true;
      anchor = transformPoint(b.frame, {-b.center.x * b.scale_x, -b.center.y * b.scale_y});
    }
  }
  for (const auto& p : w.polygons)
    for (const auto& q : p.points) grow(q);
  if (minx > maxx) throw WorldError(w.source, "the world is empty");
  const int margin = 2;
  Point2D origin{std::floor(minx / res) * res - margin * res, std::floor(miny / res) * res - margin * res};
  if (anchored) {
    origin.x = anchor.x - std::ceil((anchor.x - minx) / res - 1e-9) * res - margin * res;
    origin.y = anchor.y - std::ceil((anchor.y - miny) / res - 1e-9) * res - margin * res;
  }
  const int width = static_cast<int>(std::ceil((maxx - origin.x) / res - 1e-9)) + margin;
  const int height = static_cast<int>(std::ceil((maxy - origin.y) / res - 1e-9)) + margin;
  if (width <= 0 || height <= 0 || static_cast<double>(width) * height > 4e8)
    throw WorldError(w.source, "world extent of " + std::to_string(width) + " x " + std::to_string(height) +
                                   " cells is empty or too large; raise the resolution");
  GridMap g(width, height, res, origin);

  for (const auto& b : w.bitmaps) {
    const bool aligned = axisAligned(b.frame.yaw);
    for (int y = 0; y < b.height; ++y) {
      const uint8_t* row = &b.obstacle[static_cast<size_t>(y) * b.width];
      for (int x = 0; x < b.width;) {
        if (!row[x]) {
          ++x;
          continue;
        }
        int x1 = x;
        while (x1 < b.width && row[x1]) ++x1;  // one horizontal run of obstacle pixels
        const double lx0 = (x - b.center.x) * b.scale_x, lx1 = (x1 - b.center.x) * b.scale_x;
        const double ly0 = (y - b.center.y) * b.scale_y, ly1 = (y + 1 - b.center.y) * b.scale_y;
        if (aligned) {
          const Point2D a = transformPoint(b.frame, {lx0, ly0}), c = transformPoint(b.frame, {lx1, ly1});
          fillAxisRect(g, a.x, a.y, c.x, c.y);
        } else {
          rasterizePolygon(g, {transformPoint(b.frame, {lx0, ly0}), transformPoint(b.frame, {lx1, ly0}),
                               transformPoint(b.frame, {lx1, ly1}), transformPoint(b.frame, {lx0, ly1})});
        }
        x = x1;
      }
    }
  }
  for (const auto& p : w.polygons) rasterizePolygon(g, p.points);
  return g;
}

}  // namespace stage_like_sim
