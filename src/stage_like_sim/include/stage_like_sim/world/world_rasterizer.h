// Rasterizes a WorldDescription into the ground-truth GridMap. A cell is an
// obstacle when an obstacle shape overlaps it with positive area (so walls
// thinner than a cell never vanish; Stage also marks every cell a block edge
// touches). The grid is aligned with the first axis-aligned bitmap's pixel
// edges, so a bitmap whose pixel size equals the resolution maps 1:1.
#pragma once

#include "stage_like_sim/world/grid_map.h"
#include "stage_like_sim/world/world_description.h"

namespace stage_like_sim {

GridMap rasterizeWorld(const WorldDescription& world, double resolution);

// Marks the cells a polygon (world frame) overlaps. Convex polygons use an
// exact separating-axis test; others, cell centres inside plus every cell an
// edge crosses.
void rasterizePolygon(GridMap& grid, const std::vector<Point2D>& polygon);

}  // namespace stage_like_sim
