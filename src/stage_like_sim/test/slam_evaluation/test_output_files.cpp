#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "stage_like_sim/slam_evaluation/output_files.h"

using namespace stage_like_sim;
using namespace stage_like_sim::slam_evaluation;

namespace {

std::string readAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

TEST(OutputFiles, TumLineOfAPlanarPose) {
  EXPECT_EQ(tumLine(12.5, Pose2D{1.0, -2.0, M_PI / 2}), "12.500000 1.000000 -2.000000 0 0 0 0.707106781 0.707106781\n");
  EXPECT_EQ(tumLine(0.0, Pose2D{}), "0.000000 0.000000 0.000000 0 0 0 0.000000000 1.000000000\n");
}

// map_server's trinary image, top row first, and a YAML that names the image without its folder.
TEST(OutputFiles, MapServerMapIsTrinaryTopRowFirst) {
  char tmpl[] = "/tmp/stage_like_sim_eval_XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  slam::OccupancyGridData map;
  map.width = 3;
  map.height = 2;
  map.resolution = 0.05;
  map.origin_x = -1.5;
  map.origin_y = 2.0;
  map.data = {-1, 0, 100, 64, 65, 0};  // bottom row, then top row
  ASSERT_TRUE(writeMapServerMap(map, dir + "/final"));
  EXPECT_EQ(readAll(dir + "/final.pgm"), std::string("P5\n3 2\n255\n") + std::string("\xfe\x00\xfe\xcd\xfe\x00", 6));
  EXPECT_EQ(readAll(dir + "/final.yaml"), "image: final.pgm\nresolution: 0.05\norigin: [-1.5, 2, 0.0]\nnegate: 0\n"
                                          "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_FALSE(writeMapServerMap(map, dir + "/no_such_folder/final"));
}
