// gtest of the nodes' message conversions (beside them: they include ROS). The map sent to the layout service is the request's map again.
#include <gtest/gtest.h>

#include "ros_conversions.h"

using namespace partial_map;

static nav_msgs::OccupancyGrid requestMap() {
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = "map";
  m.info.width = 4;
  m.info.height = 3;
  m.info.resolution = 0.1f;
  m.info.origin.position.x = -12.35;
  m.info.origin.position.y = 7.05;
  m.info.origin.orientation.w = 1.0;
  m.data = {-1, 0, 0, 100, -1, 0, 65, 100, -1, -1, 0, 30};
  return m;
}

TEST(RosConversions, OccupancyGridRoundTripKeepsCellsResolutionAndOrigin) {
  const nav_msgs::OccupancyGrid in = requestMap();
  GridMap grid;
  std::string error;
  ASSERT_TRUE(toGridMap(in, &grid, &error)) << error;
  const nav_msgs::OccupancyGrid out = toOccupancyGrid(grid, "map", ros::Time(12.5));
  EXPECT_EQ(out.header.frame_id, "map");
  EXPECT_EQ(out.header.stamp, ros::Time(12.5));
  EXPECT_EQ(out.info.width, in.info.width);
  EXPECT_EQ(out.info.height, in.info.height);
  EXPECT_EQ(out.info.resolution, in.info.resolution);  // the same float, bit for bit
  EXPECT_EQ(out.info.origin.position.x, in.info.origin.position.x);
  EXPECT_EQ(out.info.origin.position.y, in.info.origin.position.y);
  EXPECT_EQ(out.info.origin.orientation.w, 1.0);
  EXPECT_EQ(out.data, in.data);
}

TEST(RosConversions, RejectsMapsTheGridCannotHold) {
  GridMap grid;
  std::string error;
  nav_msgs::OccupancyGrid m = requestMap();
  m.data.pop_back();
  EXPECT_FALSE(toGridMap(m, &grid, &error));
  m = requestMap();
  m.info.origin.orientation.z = 0.38;
  EXPECT_FALSE(toGridMap(m, &grid, &error));
  EXPECT_NE(error.find("rotated"), std::string::npos);
}
