// Heading drift of grid_slam's front end along a corridor (doc/measurements/2026-12-17-grid-slam.md "Walls along
// cell boundaries"): drives a synthetic 60 m corridor (2 m wide, a room behind a door every 6 m on
// one side) with loop closure off and prints the final pose error for each case, over several seeds.
//   rosrun stage_like_sim corridor_drift [--length 60] [--seeds 3]
// Cases: walls on the map's cell boundaries or at cell centres; a straight drive or a weaving one
// (0.3 m sideways, one radian of phase per metre, so the heading swings by +-0.29 rad) with exact
// rotation odometry or odometry that over- or under-reports rotation by 1 % (the bound of the bundled
// worlds' odom_error, which the simulator draws uniformly within it); per-cell wall surfels
// or the wall fit over neighbours. Odometry also has white noise (1 mm, 0.5 mrad per 5 cm step).
// Along the corridor nothing constrains the pose, so the figures to read are across and heading.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "stage_like_sim/slam/grid_slam.h"
#include "synthetic_world.h"

using namespace stage_like_sim;
using namespace stage_like_sim::slam;
using stage_like_sim::slam::testing::LaserConfig;
using stage_like_sim::slam::testing::SyntheticWorld;

namespace {
struct Case {
  const char* name;
  double wall_offset;  // 0: walls on cell boundaries, 0.05: at cell centres [m]
  double weave_amplitude, weave_period;  // sideways [m], path length per radian [m]
  double odom_yaw_scale;
};

Pose2D drive(const Case& c, bool wall_fit, double length, unsigned seed) {
  SyntheticWorld w;
  const double o = c.wall_offset;
  w.addSegment(-2.0, -1.0 + o, length + 2.0, -1.0 + o);
  w.addSegment(-2.0, -1.0 + o, -2.0, 1.0 + o);
  w.addSegment(length + 2.0, -1.0 + o, length + 2.0, 1.0 + o);
  for (double x = -2.0; x < length + 2.0; x += 6.0) {  // north wall with a 1 m door every 6 m
    w.addSegment(x, 1.0 + o, x + 5.0, 1.0 + o);
    w.addSegment(x + 5.0, 1.0 + o, x + 5.0, 4.0 + o);
  }
  w.addSegment(-2.0, 4.0 + o, length + 2.0, 4.0 + o);
  GridSlamParams p;
  p.loop.enabled = false;
  p.matcher.wall_fit_over_neighbours = wall_fit;
  GridSlam slam(p);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  LaserConfig laser;
  Pose2D truth, odom;
  const double a = c.weave_amplitude, per = c.weave_period;
  for (int i = 0; truth.x < length; ++i) {
    Pose2D next;
    next.x = truth.x + 0.05;  // 0.5 m/s at 10 Hz
    next.y = a * std::sin(next.x / per);
    next.yaw = std::atan2(a / per * std::cos(next.x / per), 1.0);
    Pose2D inc = between(truth, next);
    inc.x += 0.001 * noise(rng);
    inc.y += 0.001 * noise(rng);
    inc.yaw = inc.yaw * c.odom_yaw_scale + 0.0005 * noise(rng);
    odom = compose(odom, inc);
    truth = next;
    slam.addScan(w.scan(truth, laser, &rng), odom, 0.1 * i);
  }
  const Pose2D e = slam.robotPose(odom);
  return Pose2D{e.x - truth.x, e.y - truth.y, normalizeAngle(e.yaw - truth.yaw)};
}
}  // namespace

int main(int argc, char** argv) {
  double length = 60.0;
  int seeds = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--length")) length = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seeds")) seeds = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: corridor_drift [--length M] [--seeds N]\n");
      return 2;
    }
  }
  if (!(length > 1.0) || seeds < 1) {
    std::fprintf(stderr, "corridor_drift: --length must exceed 1 m and --seeds be at least 1\n");
    return 2;
  }
  const std::vector<Case> cases = {
      {"walls on cell boundaries, straight", 0.0, 0.0, 7.0, 1.0},
      {"walls at cell centres, straight", 0.05, 0.0, 7.0, 1.0},
      {"walls at cell centres, weaving, odometry yaw x1.00", 0.05, 0.3, 1.0, 1.0},
      {"walls at cell centres, weaving, odometry yaw x1.01", 0.05, 0.3, 1.0, 1.01},
      {"walls at cell centres, weaving, odometry yaw x0.99", 0.05, 0.3, 1.0, 0.99},
  };
  std::printf("%.0f m corridor, %d seeds, loop closure off; final error: across [m] / heading [rad], worst of the seeds\n",
              length, seeds);
  std::printf("%-52s | %-24s | %-24s\n", "case", "per-cell surfels", "wall fit over neighbours");
  for (const Case& c : cases) {
    std::string cols[2];
    for (int fit = 0; fit < 2; ++fit) {
      double worst_y = 0.0, worst_yaw = 0.0;
      for (int s = 1; s <= seeds; ++s) {
        const Pose2D e = drive(c, fit == 1, length, static_cast<unsigned>(s));
        if (std::abs(e.y) > std::abs(worst_y)) worst_y = e.y;
        if (std::abs(e.yaw) > std::abs(worst_yaw)) worst_yaw = e.yaw;
      }
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%+.3f / %+.4f", worst_y, worst_yaw);
      cols[fit] = buf;
    }
    std::printf("%-52s | %-24s | %-24s\n", c.name, cols[0].c_str(), cols[1].c_str());
  }
  return 0;
}
