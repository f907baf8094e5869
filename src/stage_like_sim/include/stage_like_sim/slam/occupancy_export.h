// Conversion of the log-odds grid to the nav_msgs/OccupancyGrid convention
// (row-major from the bottom-left cell, 0..100, -1 unknown), cropped to the
// observed cells so the published map grows with the explored area.
#pragma once

#include <cstdint>
#include <vector>

#include "stage_like_sim/slam/log_odds_grid.h"

namespace stage_like_sim {
namespace slam {

struct ExportParams {
  // Trinary output, as gmapping publishes: 100 when p >= occupied_threshold, else 0.
  // With probabilities = true, observed cells get round(100 p) instead.
  double occupied_threshold = 0.65;
  bool probabilities = false;
};

struct OccupancyGridData {
  int width = 0;
  int height = 0;
  double resolution = 0.0;
  double origin_x = 0.0;  // map-frame position of the bottom-left corner of cell (0, 0) [m]
  double origin_y = 0.0;
  std::vector<std::int8_t> data;
};

// An empty grid (width = height = 0) when nothing has been observed yet.
OccupancyGridData exportOccupancy(const LogOddsGrid& grid, const ExportParams& params = ExportParams());

}  // namespace slam
}  // namespace stage_like_sim
