// Disc footprint vs. obstacle squares (see disc_collision.h).
#include "stage_like_sim/world/disc_collision.h"

#include <algorithm>
#include <cmath>

#include "stage_like_sim/world/distance_transform.h"

namespace stage_like_sim {

DiscCollisionChecker::DiscCollisionChecker(const GridMap& grid, double radius) : grid_(grid), radius_(radius) {
  // Seeds: obstacle cells and a one-cell frame around the grid (outside is blocked).
  const int w = grid.width(), h = grid.height(), W = w + 2, H = h + 2;
  std::vector<uint8_t> seeds(static_cast<size_t>(W) * H, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) seeds[static_cast<size_t>(y + 1) * W + x + 1] = grid.occupied(x, y);
  const auto sq = squaredDistanceTransform(seeds, W, H);
  clearance_.resize(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      clearance_[grid.index(x, y)] =
          std::sqrt(sq[static_cast<size_t>(y + 1) * W + x + 1]) * static_cast<float>(grid.resolution());
}

bool discOverlapsObstacle(const GridMap& grid, double x, double y, double radius) {
  if (!grid.inside(grid.cellX(x), grid.cellY(y))) return true;
  const int ix0 = grid.cellX(x - radius), ix1 = grid.cellX(x + radius);
  const int iy0 = grid.cellY(y - radius), iy1 = grid.cellY(y + radius);
  const double r2 = radius * radius;
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      const Point2D gap = pointToCellGap(grid.geometry(), {x, y}, ix, iy);
      if (gap.x * gap.x + gap.y * gap.y < r2 && grid.blocked(ix, iy)) return true;
    }
  return false;
}

bool DiscCollisionChecker::collides(double x, double y) const {
  const int cx = grid_.cellX(x), cy = grid_.cellY(y);
  if (!grid_.inside(cx, cy)) return true;
  // Fast accept: the point is within res/sqrt(2) of its cell centre and every point of an
  // obstacle square within res/sqrt(2) of that square's centre.
  if (clearance_[grid_.index(cx, cy)] >= radius_ + grid_.resolution() * M_SQRT2 + 1e-9) return false;
  return discOverlapsObstacle(grid_, x, y, radius_);
}

}  // namespace stage_like_sim
