// The navigator's reading of a lockstep step (lockstep_view.h): what the earlier stages announced,
// when the planner has finished a goal, which steps it handles.
#include <gtest/gtest.h>

#include "partial_map/lockstep_view.h"

using partial_map::LockstepStepFilter;
using partial_map::LockstepView;

TEST(LockstepView, LargestAnnouncedValueOverConsumers) {
  LockstepView v;
  EXPECT_FALSE(v.has("map_stamp"));
  EXPECT_EQ(v.max("map_stamp", 7u), 7u);
  v.add("grid_slam", {"map_stamp", "scans_dropped"}, {100, 0});
  v.add("move_base", {"cmd_vel", "goals_received", "goals_finished"}, {12, 2, 1});
  v.add("other", {"map_stamp"}, {50});
  v.add("broken", {"map_stamp", "cmd_vel"}, {999});  // values shorter than keys: the unmatched key is ignored
  EXPECT_TRUE(v.has("map_stamp"));
  EXPECT_EQ(v.max("map_stamp"), 999u);
  EXPECT_EQ(v.max("cmd_vel"), 12u);
  EXPECT_EQ(v.scansDropped(), 0u);
}

TEST(LockstepView, GoalFinishedOnlyWhenThePlannerSaysSo) {
  LockstepView none;
  EXPECT_FALSE(none.goalFinished(1));  // no planner answer: the goal is still running
  LockstepView v;
  v.add("move_base", {"goals_received", "goals_finished"}, {1, 0});
  EXPECT_FALSE(v.goalFinished(1));  // accepted, active
  EXPECT_FALSE(v.goalFinished(0));  // no goal sent
  v.add("move_base", {"goals_received", "goals_finished"}, {1, 1});
  EXPECT_TRUE(v.goalFinished(1));
  EXPECT_FALSE(v.goalFinished(2));  // the second goal has not even arrived
  v.add("move_base", {"goals_received", "goals_finished"}, {2, 1});
  EXPECT_FALSE(v.goalFinished(2));
}

TEST(LockstepStepFilter, EachAddressedStepOnceInOrder) {
  LockstepStepFilter f("navigator");
  EXPECT_FALSE(f.accept(50, {"grid_slam"}));  // another stage's release
  EXPECT_TRUE(f.accept(50, {"navigator"}));
  f.answered(50);
  EXPECT_FALSE(f.accept(50, {"navigator"}));  // the latched message again
  EXPECT_FALSE(f.accept(40, {"navigator"}));
  EXPECT_TRUE(f.accept(100, {"a", "navigator"}));
  EXPECT_EQ(f.last(), 50);
}
