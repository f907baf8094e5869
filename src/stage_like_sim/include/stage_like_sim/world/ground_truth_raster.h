// The ground truth the simulator serves (/simulator/ground_truth, doc/interfaces.md, Measurements): the
// reachable area on a grid of about the requested resolution, in the nav_msgs/OccupancyGrid convention
// (row-major from the bottom-left cell; 0 reachable free, 100 obstacle, -1 free but unreachable).
// Coarser than the world grid by a whole factor k: each k x k block takes its majority class, ties
// going to reachable, then to obstacle, so that thin passages stay reachable.
#pragma once

#include <cstdint>
#include <vector>

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/world/grid_map.h"
#include "stage_like_sim/world/reachable_area.h"

namespace stage_like_sim {

struct GroundTruthRaster {
  int width = 0;
  int height = 0;
  double resolution = 0.0;  // the world grid's times the block factor
  Point2D origin;           // world position of the bottom-left corner of cell (0, 0), the world grid's
  std::vector<std::int8_t> data;
};

// Block factor k = round(want_resolution / grid resolution), at least 1; 1 when want_resolution is not
// coarser than the grid. Blocks at the top and right edges are the cells that are left.
GroundTruthRaster groundTruthRaster(const GridMap& grid, const ReachableArea& reachable, double want_resolution);

// The raster's obstacle cells (value 100) as a grid of the same geometry: the true walls that
// /simulator/map_alignment measures a map against (slam_evaluation/map_alignment.h).
GridMap obstacleGrid(const GroundTruthRaster& raster);

}  // namespace stage_like_sim
