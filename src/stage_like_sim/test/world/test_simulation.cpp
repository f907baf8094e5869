// The simulation loop: event rates, determinism for a seed, odometry drift, command timeout.
#include <gtest/gtest.h>

#include "stage_like_sim/world/simulation.h"
#include "stage_like_sim/world/world_loader.h"

using namespace stage_like_sim;

static const std::string kFixtures = FIXTURE_DIR;

static Simulation makeSim(uint64_t seed) {
  const LoadedWorld w = loadWorld(kFixtures + "/simple.world", WorldLoadOptions{});
  SimulationConfig c;
  c.seed = seed;
  return Simulation(w.grid, w.start, c);
}

TEST(Simulation, EventRatesFollowSimulatedTime) {
  Simulation sim = makeSim(1);
  int scans = 0, odoms = 0;
  for (int k = 0; k < 1000; ++k) {  // 10 s at 100 Hz
    const auto ev = sim.step();
    scans += ev.scan;
    odoms += ev.odom;
  }
  EXPECT_NEAR(sim.time(), 10.0, 1e-9);
  EXPECT_EQ(scans, 100);
  EXPECT_EQ(odoms, 200);
  EXPECT_EQ(sim.ranges().size(), 541u);
}

static std::vector<float> drive(Simulation& sim, Pose2D* odom_out) {
  std::vector<float> all;
  for (int k = 0; k < 800; ++k) {
    if (k % 10 == 0) sim.setCommand(0.5, k < 400 ? 0.2 : -0.3);
    if (sim.step().scan) all.insert(all.end(), sim.ranges().begin(), sim.ranges().end());
  }
  *odom_out = sim.odomPose();
  return all;
}

TEST(Simulation, DeterministicForASeed) {
  Simulation a = makeSim(42), b = makeSim(42), c = makeSim(43);
  Pose2D pa, pb, pc;
  const auto ra = drive(a, &pa), rb = drive(b, &pb), rc = drive(c, &pc);
  EXPECT_EQ(ra, rb);
  EXPECT_DOUBLE_EQ(pa.x, pb.x);
  EXPECT_DOUBLE_EQ(pa.yaw, pb.yaw);
  EXPECT_NE(ra, rc);
  EXPECT_NE(pa.x, pc.x);
  EXPECT_DOUBLE_EQ(a.truePose().x, c.truePose().x);  // noise never changes the true motion
}

TEST(Simulation, DefaultOdometryDriftsALittle) {
  // Straight 4 m: odometry must differ from the truth (zero noise is not the default)
  // but stay realistic (a few percent).
  Simulation sim = makeSim(5);
  for (int k = 0; k < 1000; ++k) {
    if (k % 10 == 0) sim.setCommand(0.5, 0.0);
    sim.step();
  }
  const Pose2D truth = between(sim.start(), sim.truePose());
  const Pose2D odom = sim.odomPose();
  EXPECT_GT(truth.x, 4.0);
  const double err = std::hypot(odom.x - truth.x, odom.y - truth.y);
  EXPECT_GT(err, 1e-4);
  EXPECT_LT(err, 0.05 * truth.x);
  EXPECT_LT(std::fabs(normalizeAngle(odom.yaw - truth.yaw)), 0.05);
}

TEST(Simulation, RobotStopsWithoutCommandsAfterTheTimeout) {
  Simulation sim = makeSim(1);
  sim.setCommand(0.5, 0.0);
  for (int k = 0; k < 300; ++k) sim.step();  // 3 s, timeout 1 s
  const double x = sim.truePose().x;
  EXPECT_GT(x, -5.0 + 0.3);
  EXPECT_LT(x, -5.0 + 0.6);
  for (int k = 0; k < 100; ++k) sim.step();
  EXPECT_DOUBLE_EQ(sim.truePose().x, x);
}

TEST(Simulation, StallIsReportedAtTheNextOdometryEvent) {
  Simulation sim = makeSim(1);
  bool stalled = false;
  for (int k = 0; k < 4000 && !stalled; ++k) {
    sim.setCommand(0.5, 0.0);
    if (sim.step().odom) stalled = sim.stalledSinceLastOdom();
  }
  // From (-5, 0) heading +x the robot crosses the door and stops 0.2 m from the east wall.
  EXPECT_TRUE(stalled);
  EXPECT_NEAR(sim.truePose().x, 9.8 - 0.2, 2e-3);
}
