// /scan comes from the ranger with the most samples unless one is named.
#include <gtest/gtest.h>

#include "stage_like_sim/world/laser_selection.h"
#include "stage_like_sim/world/stage_world_loader.h"

using namespace stage_like_sim;

static const std::string kFixtures = FIXTURE_DIR;

TEST(LaserSelection, MostSamplesWinsOverTheSonarRing) {
  const WorldDescription w = loadStageWorld(kFixtures + "/simple.world");
  const RangerSpec* r = selectLaser(w.robot.rangers, "");
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->name, "lidar");
  EXPECT_EQ(r->samples, 541);
}

TEST(LaserSelection, ANamedRangerIsUsedEvenWithFewerSamples) {
  const WorldDescription w = loadStageWorld(kFixtures + "/simple.world");
  const RangerSpec* r = selectLaser(w.robot.rangers, "p2dx_sonar");
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->samples, 1);
  EXPECT_NEAR(r->pose.yaw, M_PI / 2, 1e-12);  // the first transducer of the ring
  EXPECT_EQ(selectLaser(w.robot.rangers, "no_such_ranger"), nullptr);
}

TEST(LaserSelection, TiesKeepWorldFileOrderAndEmptyListGivesNothing) {
  std::vector<RangerSpec> rs(3);
  rs[0].name = "a";
  rs[0].samples = 100;
  rs[1].name = "b";
  rs[1].samples = 200;
  rs[2].name = "c";
  rs[2].samples = 200;
  EXPECT_EQ(selectLaser(rs, "")->name, "b");
  EXPECT_EQ(selectLaser({}, ""), nullptr);
}
