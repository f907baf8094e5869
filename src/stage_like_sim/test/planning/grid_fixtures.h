// Small hand-made occupancy grids shared by the planning tests.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "stage_like_sim/planning/costmap_inflation.h"

namespace fixtures {

namespace sp = stage_like_sim::planning;

// Grid from rows of text, top row first (like looking at the map): '#' occupied, '.' free, '?' unknown.
inline sp::OccupancyGrid gridFromAscii(const std::vector<std::string>& rows, double resolution = 0.1) {
  sp::OccupancyGrid g;
  g.geometry.height = static_cast<int>(rows.size());
  g.geometry.width = static_cast<int>(rows.front().size());
  g.geometry.resolution = resolution;
  g.data.assign(g.geometry.size(), 0);
  for (int r = 0; r < g.geometry.height; ++r)
    for (int c = 0; c < g.geometry.width; ++c) {
      const char ch = rows[r][c];
      g.data[g.geometry.index(c, g.geometry.height - 1 - r)] = ch == '#' ? 100 : ch == '?' ? -1 : 0;
    }
  return g;
}

inline sp::OccupancyGrid emptyGrid(int w, int h, double resolution = 0.1, int8_t value = 0) {
  sp::OccupancyGrid g;
  g.geometry.width = w;
  g.geometry.height = h;
  g.geometry.resolution = resolution;
  g.data.assign(g.geometry.size(), value);
  return g;
}

inline void fillRect(sp::OccupancyGrid& g, int x0, int y0, int x1, int y1, int8_t value = 100) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if (g.geometry.inBounds(x, y)) g.data[g.geometry.index(x, y)] = value;
}

// Border walls of one cell.
inline void addBorder(sp::OccupancyGrid& g) {
  const int w = g.geometry.width, h = g.geometry.height;
  fillRect(g, 0, 0, w - 1, 0);
  fillRect(g, 0, h - 1, w - 1, h - 1);
  fillRect(g, 0, 0, 0, h - 1);
  fillRect(g, w - 1, 0, w - 1, h - 1);
}

inline sp::OccupancyGrid randomGrid(int w, int h, double p_occupied, double p_unknown, std::mt19937& rng) {
  sp::OccupancyGrid g = emptyGrid(w, h);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (auto& v : g.data) {
    const double r = u(rng);
    v = r < p_occupied ? 100 : r < p_occupied + p_unknown ? -1 : 0;
  }
  return g;
}

}  // namespace fixtures
