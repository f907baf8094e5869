// The closed-form capsule-vs-cell distance agrees with libfcl's GJK distance between a capsule and
// a box, and the trajectory check is conservative for the true (curved) motion of the disc.
#include <gtest/gtest.h>

#include <fcl/fcl.h>

#include <cmath>
#include <random>

#include "grid_fixtures.h"
#include "stage_like_sim/planning/disc_footprint_check.h"
#include "stage_like_sim/planning/path_follower.h"

using namespace stage_like_sim;  // shared geometry (Pose2D, Point2D, normalizeAngle)
using namespace stage_like_sim::planning;

namespace {
// FCL's capsule lies along its local z axis: turn it into the plane along segment [a, b].
fcl::CollisionObjectd makeCapsule(const Point2D& a, const Point2D& b, double radius) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = fcl::Vector3d(0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.0);
  tf.linear() = (Eigen::AngleAxisd(std::atan2(b.y - a.y, b.x - a.x), Eigen::Vector3d::UnitZ()) *
                 Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()))
                    .toRotationMatrix();
  return fcl::CollisionObjectd(std::make_shared<fcl::Capsuled>(radius, len), tf);
}

// A cell as a box that spans the capsule's height, so 3-D distance = planar distance.
fcl::CollisionObjectd makeCell(const GridGeometry& g, int cx, int cy) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  const Point2D c = g.cellCenter(cx, cy);
  tf.translation() = fcl::Vector3d(c.x, c.y, 0.0);
  return fcl::CollisionObjectd(std::make_shared<fcl::Boxd>(g.resolution, g.resolution, 4.0), tf);
}
}  // namespace

TEST(DiscFootprintCheck, SegmentToCellDistanceMatchesFcl) {
  GridGeometry g;
  g.width = g.height = 20;
  g.resolution = 0.1;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 2.0);
  std::uniform_int_distribution<int> cell(5, 14);
  const double rho = 0.05;  // the capsule's own radius: FCL gives distance(segment, box) - rho
  int compared = 0, colliding = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Point2D a{u(rng), u(rng)};
    const double ang = u(rng) * M_PI, len = 0.02 + 0.25 * u(rng);
    const Point2D b{a.x + len * std::cos(ang), a.y + len * std::sin(ang)};
    const int cx = cell(rng), cy = cell(rng);
    const double d = segmentToCellDistance(g, a, b, cx, cy);
    const fcl::CollisionObjectd capsule = makeCapsule(a, b, rho), box = makeCell(g, cx, cy);
    if (d > rho + 1e-3) {
      fcl::DistanceRequestd req;
      req.gjk_solver_type = fcl::GST_INDEP;
      fcl::DistanceResultd res;
      fcl::distance(&capsule, &box, req, res);
      EXPECT_NEAR(res.min_distance, d - rho, 1e-4) << "trial " << trial;
      ++compared;
    } else if (d < rho - 1e-3) {
      fcl::CollisionRequestd req;
      fcl::CollisionResultd res;
      fcl::collide(&capsule, &box, req, res);
      EXPECT_TRUE(res.isCollision()) << "trial " << trial << " d=" << d;
      ++colliding;
    }
  }
  EXPECT_GT(compared, 2000);
  EXPECT_GT(colliding, 10);
}

TEST(DiscFootprintCheck, TrajectoryClearanceIsConservativeOnArcs) {
  std::mt19937 rng(5);
  OccupancyGrid grid = fixtures::randomGrid(40, 40, 0.05, 0.0, rng);
  const Costmap cm = inflateOccupancyGrid(grid, InflationParams());
  std::uniform_real_distribution<double> pos(1.0, 3.0), vel(0.05, 0.6), rot(-1.5, 1.5), yaw(-M_PI, M_PI);
  FollowerParams fp;
  PathFollower follower(fp);
  FollowerParams fine_params = fp;
  fine_params.sim_dt = 0.001;
  PathFollower fine(fine_params);
  for (int trial = 0; trial < 300; ++trial) {
    const Pose2D start{pos(rng), pos(rng), yaw(rng)};
    const VelocityCommand cmd{vel(rng), rot(rng)};
    const double cap = 0.5;
    const double coarse = trajectoryClearance(cm, follower.rollout(start, cmd, 1.0), cap);
    double dense = cap;
    for (const Pose2D& p : fine.rollout(start, cmd, 1.0))
      dense = std::min(dense, segmentClearance(cm, {p.x, p.y}, {p.x, p.y}, cap));
    EXPECT_LE(coarse, dense + 1e-9) << "trial " << trial;
    EXPECT_GT(coarse, dense - 0.02) << "the bound should stay tight (trial " << trial << ")";
  }
}

TEST(DiscFootprintCheck, DiscOverlapAtCellBoundary) {
  OccupancyGrid grid = fixtures::emptyGrid(10, 10);
  grid.data[grid.geometry.index(5, 5)] = 100;  // square [0.5, 0.6) x [0.5, 0.6)
  const Costmap cm = inflateOccupancyGrid(grid, InflationParams());
  EXPECT_TRUE(discCollides(cm, {0.29 + 0.01, 0.55}, 0.2 + 1e-6));
  EXPECT_FALSE(discCollides(cm, {0.29, 0.55}, 0.2));
  // Diagonal: the nearest point is the corner (0.5, 0.5).
  EXPECT_FALSE(discCollides(cm, {0.5 - 0.15, 0.5 - 0.15}, 0.2));
  EXPECT_TRUE(discCollides(cm, {0.5 - 0.14, 0.5 - 0.14}, 0.2));
}

TEST(DiscFootprintCheck, EarlyExitCheckAgreesWithClearance) {
  std::mt19937 rng(9);
  const Costmap cm = inflateOccupancyGrid(fixtures::randomGrid(40, 40, 0.04, 0.0, rng), InflationParams());
  std::uniform_real_distribution<double> pos(1.0, 3.0), vel(0.05, 0.6), rot(-1.5, 1.5), yaw(-M_PI, M_PI);
  PathFollower follower;
  int hits = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const std::vector<Pose2D> poses =
        follower.rollout({pos(rng), pos(rng), yaw(rng)}, {vel(rng), rot(rng)}, 1.0);
    const bool collides = trajectoryCollides(cm, poses, 0.2);
    EXPECT_EQ(collides, trajectoryClearance(cm, poses, 0.5) <= 0.2) << "trial " << trial;
    hits += collides;
  }
  EXPECT_GT(hits, 50);
  EXPECT_LT(hits, 450);
}
