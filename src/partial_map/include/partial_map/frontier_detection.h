// Frontier detection, thesis §4.2.1 (Algorithm 2).
#pragma once
#include <functional>
#include <vector>

#include "partial_map/grid_map.h"

namespace partial_map {

struct Frontier {
  int id = 0;
  std::vector<Cell> cells;
  Cell candidate;  // filled by computeCandidateLocation (Algorithm 3)
};

struct FrontierParams {
  // Frontiers with fewer cells are dropped (noise in the SLAM map produces single-cell frontiers).
  int min_size = 3;
};

// Free cells connected to `start` by a 4-connected path of free cells (the isReachable test of
// Algorithm 2, done once for all cells by a breadth-first search). Mask indexed like the grid.
std::vector<uint8_t> reachableFreeCells(const GridMap& grid, const Cell& start);

// Edge cells: free cells 4-adjacent to at least one unknown cell (findEdgeCells).
bool isEdgeCell(const GridMap& grid, int x, int y);

// Algorithm 2: edge cells reachable from `robot`, minus the `excluded` ones (blacklisted goals),
// grouped into frontiers of 8-adjacent cells (createFrontiers); ids are 0..n-1 in scan order.
// Candidates are filled in with the middle-point rule. Returns no frontier when `robot` is not free.
std::vector<Frontier> detectFrontiers(const GridMap& grid, const Cell& robot, const FrontierParams& params,
                                      const std::function<bool(const Cell&)>& excluded = nullptr);

}  // namespace partial_map
