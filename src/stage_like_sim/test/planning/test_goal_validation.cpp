// Blocked-goal detection: a goal in (or too close to) a wall is refused with a reason; one just
// beside a wall is moved to the nearest traversable cell within the tolerance.
#include <gtest/gtest.h>

#include "grid_fixtures.h"
#include "stage_like_sim/planning/goal_validation.h"

using namespace stage_like_sim;  // shared geometry (Pose2D, Point2D, normalizeAngle)
using namespace stage_like_sim::planning;

namespace {
Costmap roomWithThickWall() {
  OccupancyGrid grid = fixtures::emptyGrid(40, 30);
  fixtures::addBorder(grid);
  fixtures::fillRect(grid, 18, 0, 21, 29);  // 0.4 m thick wall at x in [1.8, 2.2)
  fixtures::fillRect(grid, 30, 20, 35, 25, -1);
  return inflateOccupancyGrid(grid, InflationParams());
}
}  // namespace

TEST(GoalValidation, FreeGoalIsKept) {
  const GoalValidation v = validateGoal(roomWithThickWall(), {0.85, 1.45}, 0.2);
  EXPECT_EQ(v.status, GoalCheck::kTraversable);
  EXPECT_EQ(v.cell_x, 8);
  EXPECT_EQ(v.cell_y, 14);
}

TEST(GoalValidation, GoalInsideAWallIsRejectedWithAReason) {
  const GoalValidation v = validateGoal(roomWithThickWall(), {2.0, 1.5}, 0.2);
  EXPECT_EQ(v.status, GoalCheck::kInObstacle);
  EXPECT_NE(v.reason.find("inside a known obstacle"), std::string::npos) << v.reason;
}

TEST(GoalValidation, GoalBesideAWallIsMovedWithinTolerance) {
  const Costmap cm = roomWithThickWall();
  const Point2D goal{1.72, 1.5};  // inscribed: 0.08 m from the wall face
  const GoalValidation v = validateGoal(cm, goal, 0.2);
  ASSERT_EQ(v.status, GoalCheck::kAdjusted);
  EXPECT_TRUE(cm.isTraversable(v.cell_x, v.cell_y));
  const Point2D c = cm.geometry.cellCenter(v.cell_x, v.cell_y);
  EXPECT_LE(std::hypot(c.x - goal.x, c.y - goal.y), 0.2);
  // With no tolerance the same goal counts as blocked.
  const GoalValidation strict = validateGoal(cm, goal, 0.0);
  EXPECT_EQ(strict.status, GoalCheck::kInObstacle);
  EXPECT_NE(strict.reason.find("closer to an obstacle"), std::string::npos) << strict.reason;
}

TEST(GoalValidation, UnknownGoalIsTraversable) {
  EXPECT_EQ(validateGoal(roomWithThickWall(), {3.25, 2.25}, 0.0).status, GoalCheck::kTraversable);
}

TEST(GoalValidation, GoalOffTheGridIsRejected) {
  const GoalValidation v = validateGoal(roomWithThickWall(), {-5.0, 1.0}, 0.2);
  EXPECT_EQ(v.status, GoalCheck::kInObstacle);
  EXPECT_FALSE(v.reason.empty());
}

TEST(GoalValidation, BlockedPathPointFound) {
  const Costmap cm = roomWithThickWall();
  const std::vector<Point2D> path{{0.5, 1.5}, {1.0, 1.5}, {1.5, 1.5}, {2.0, 1.5}, {2.5, 1.5}};
  EXPECT_EQ(firstBlockedPathPoint(cm, path, 0, {0.5, 1.5}, 0.2), 3);
  const std::vector<Point2D> clear{{0.5, 1.5}, {1.0, 1.5}, {1.0, 2.0}};
  EXPECT_EQ(firstBlockedPathPoint(cm, clear, 0, {0.5, 1.5}, 0.2), -1);
}
