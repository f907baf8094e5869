// The planning costmap: per-cell cost on costmap_2d's scale plus the two facts the planner and the
// controller need separately (is the cell a known obstacle? is it unknown?).
#pragma once

#include <cstdint>
#include <vector>

#include "stage_like_sim/planning/occupancy_grid.h"

namespace stage_like_sim {
namespace planning {

// costmap_2d's cost values, so the semantics carry over to anyone used to move_base.
constexpr uint8_t kFreeSpace = 0;
constexpr uint8_t kMaxInflatedCost = 252;  // highest cost of a cell the robot centre may occupy
constexpr uint8_t kInscribed = 253;        // the disc footprint centred here would touch an obstacle
constexpr uint8_t kLethal = 254;           // the cell itself is a known obstacle

struct Costmap {
  GridGeometry geometry;
  std::vector<uint8_t> cost;      // kFreeSpace .. kLethal
  std::vector<uint8_t> occupied;  // 1 = known obstacle (what the footprint must never overlap)
  std::vector<uint8_t> unknown;   // 1 = never observed (traversable, as move_base's allow_unknown)

  bool empty() const { return geometry.width <= 0 || geometry.height <= 0; }
  bool isOccupied(int cx, int cy) const {
    return geometry.inBounds(cx, cy) && occupied[geometry.index(cx, cy)] != 0;
  }
  // Cells outside the grid are unknown space: free to plan through, with no obstacle.
  uint8_t costAt(int cx, int cy) const {
    return geometry.inBounds(cx, cy) ? cost[geometry.index(cx, cy)] : kFreeSpace;
  }
  // The robot centre may stand here without its footprint touching a known obstacle.
  bool isTraversable(int cx, int cy) const { return costAt(cx, cy) < kInscribed; }

  // A copy grown (with unknown cells) so that every given point lies at least margin metres inside
  // it: goals beyond the mapped area are still plannable, as unknown space is traversable.
  Costmap grownToInclude(const std::vector<Point2D>& points, double margin) const;
  bool contains(const Point2D& p, double margin) const;
};

// Occupancy values (0..100, -1) for publishing the costmap, with costmap_2d's translation table so
// rviz's "costmap" colour scheme shows it as it shows move_base's: free 0, inflated 1..98,
// inscribed 99, lethal 100; unknown cells -1 unless inscribed.
std::vector<int8_t> costmapToOccupancyValues(const Costmap& costmap);

}  // namespace planning
}  // namespace stage_like_sim
