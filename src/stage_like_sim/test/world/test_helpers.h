// Small helpers shared by the world gtests: temporary files and a grid builder.
#pragma once

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "stage_like_sim/world/grid_map.h"

namespace test_helpers {

inline std::string tempDir() {
  char tmpl[] = "/tmp/stage_like_sim_test_XXXXXX";
  const char* d = mkdtemp(tmpl);
  return d ? std::string(d) : std::string("/tmp");
}

inline std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Binary PGM (P5), rows top to bottom, one byte per pixel.
inline std::string writePgm(const std::string& dir, const std::string& name, int w, int h,
                            const std::vector<unsigned char>& px) {
  std::string s = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  s.append(reinterpret_cast<const char*>(px.data()), px.size());
  return writeFile(dir, name, s);
}

// Grid from ASCII rows, top row first ('#' = obstacle), origin (0, 0).
inline stage_like_sim::GridMap gridFromAscii(const std::vector<std::string>& rows, double res) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  stage_like_sim::GridMap g(w, h, res, {0.0, 0.0});
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) g.set(x, h - 1 - r, rows[r][x] == '#');
  return g;
}

}  // namespace test_helpers
