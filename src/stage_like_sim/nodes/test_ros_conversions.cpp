// The nodes' message conversions (ros_conversions.h), without a master.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "ros_conversions.h"
#include "stage_like_sim/world/simulation_stepper.h"

using namespace ros_conversions;

TEST(RosConversions, YawRoundTripsThroughAQuaternionAboutZ) {
  for (double yaw : {0.0, 0.3, -1.2, M_PI - 1e-9, -M_PI + 1e-9}) {
    const geometry_msgs::Quaternion q = quaternionOfYaw(yaw);
    EXPECT_DOUBLE_EQ(q.x, 0.0);
    EXPECT_DOUBLE_EQ(q.y, 0.0);
    EXPECT_NEAR(q.z, std::sin(yaw / 2), 1e-15);
    EXPECT_NEAR(q.w, std::cos(yaw / 2), 1e-15);
    EXPECT_NEAR(yawOf(q), yaw, 1e-9);
  }
}

TEST(RosConversions, PosesAndTransformsBothWays) {
  const stage_like_sim::Pose2D p{1.5, -2.0, 0.7};
  const stage_like_sim::Pose2D from_pose = pose2DOf(poseMsg(p));
  const stage_like_sim::Pose2D from_transform = pose2DOf(transformMsg(p));
  for (const auto& q : {from_pose, from_transform}) {
    EXPECT_DOUBLE_EQ(q.x, 1.5);
    EXPECT_DOUBLE_EQ(q.y, -2.0);
    EXPECT_NEAR(q.yaw, 0.7, 1e-12);
  }
  EXPECT_DOUBLE_EQ(poseMsg(p).position.z, 0.0);
  EXPECT_DOUBLE_EQ(transformMsg(p).translation.z, 0.0);
}

TEST(RosConversions, LaserScanKeepsGeometryAndRanges) {
  sensor_msgs::LaserScan m;
  m.angle_min = -1.0f;
  m.angle_increment = 0.5f;
  m.range_min = 0.1f;
  m.range_max = 8.0f;
  m.ranges = {1.0f, 2.0f, 3.0f, 4.0f, 5.0f};
  const stage_like_sim::slam::LaserScan2D s = laserScanFromMsg(m);
  EXPECT_DOUBLE_EQ(s.angle_min, -1.0);
  EXPECT_DOUBLE_EQ(s.angle_increment, 0.5);
  EXPECT_DOUBLE_EQ(s.range_max, 8.0);
  EXPECT_EQ(s.ranges, m.ranges);
}

TEST(RosConversions, OccupancyGridKeepsGeometryAndRefusesRotatedOrMisSizedMaps) {
  nav_msgs::OccupancyGrid m;
  m.info.width = 3;
  m.info.height = 2;
  m.info.resolution = 0.1f;
  m.info.origin.position.x = -1.5;
  m.info.origin.position.y = 2.0;
  m.info.origin.orientation.w = 1.0;
  m.data = {0, 100, -1, 0, 0, 100};
  stage_like_sim::slam::OccupancyGridData d;
  std::string error;
  ASSERT_TRUE(occupancyGridDataOf(m, &d, &error)) << error;
  EXPECT_EQ(d.width, 3);
  EXPECT_EQ(d.height, 2);
  EXPECT_NEAR(d.resolution, 0.1, 1e-7);
  EXPECT_DOUBLE_EQ(d.origin_x, -1.5);
  EXPECT_DOUBLE_EQ(d.origin_y, 2.0);
  EXPECT_EQ(d.data, m.data);
  m.data.pop_back();
  EXPECT_FALSE(occupancyGridDataOf(m, &d, &error));
  EXPECT_NE(error.find("5 cells for 3 x 2"), std::string::npos) << error;
  m.data.push_back(0);
  m.info.origin.orientation = quaternionOfYaw(0.3);
  EXPECT_FALSE(occupancyGridDataOf(m, &d, &error));
  EXPECT_EQ(error, "the map's origin is rotated");
}

// The simulator compares consumers' answers (ros::Time::toNSec) with its own step stamps
// (simulation_stepper.h, stepStamp): they must be the same integers for every step time.
TEST(RosConversions, StepStampsAreRosTimeNanoseconds) {
  for (double dt : {0.01, 0.005, 0.02}) {
    for (std::uint64_t k = 0; k < 1000000; ++k) {
      const double t = static_cast<double>(k) * dt;  // Simulation::time()
      ASSERT_EQ(stage_like_sim::stepStamp(t), static_cast<stage_like_sim::lockstep::Stamp>(ros::Time(t).toNSec()))
          << "t = " << t;
    }
  }
  for (double t : {0.9999999999, 1.0000000004, 2684.51, 4e9})
    EXPECT_EQ(stage_like_sim::stepStamp(t), static_cast<stage_like_sim::lockstep::Stamp>(ros::Time(t).toNSec()));
}
