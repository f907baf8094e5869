// Candidate locations, thesis §4.2.2 (Algorithm 3, getMiddlePoint).
#pragma once
#include <vector>

#include "partial_map/grid_map.h"

namespace partial_map {

// The frontier cell that splits the frontier into two halves of equal length. The frontier's
// length is its longest chain of 8-adjacent cells (found by two breadth-first sweeps: the cell
// farthest from any cell is one end, the cell farthest from that end the other); the candidate is
// the middle cell of that chain. For a straight or curved frontier this is the middle point.
Cell middlePoint(const std::vector<Cell>& frontier_cells);

}  // namespace partial_map
