#include "stage_like_sim/slam_evaluation/output_files.h"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace stage_like_sim {
namespace slam_evaluation {

bool writeMapServerMap(const slam::OccupancyGridData& map, const std::string& prefix) {
  std::ofstream pgm(prefix + ".pgm", std::ios::binary);
  pgm << "P5\n" << map.width << " " << map.height << "\n255\n";
  for (int y = map.height - 1; y >= 0; --y)  // map_server: first row is the top
    for (int x = 0; x < map.width; ++x) {
      const int v = map.data[static_cast<std::size_t>(y) * map.width + x];
      pgm.put(static_cast<char>(v < 0 ? 205 : v >= 65 ? 0 : 254));
    }
  std::ofstream yaml(prefix + ".yaml");
  const std::string image = prefix.substr(prefix.find_last_of('/') + 1) + ".pgm";
  yaml << "image: " << image << "\nresolution: " << map.resolution << "\norigin: [" << map.origin_x << ", "
       << map.origin_y << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return pgm.good() && yaml.good();
}

std::string tumLine(double stamp, const Pose2D& p) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", stamp, p.x, p.y, std::sin(p.yaw / 2),
                std::cos(p.yaw / 2));
  return buf;
}

}  // namespace slam_evaluation
}  // namespace stage_like_sim
