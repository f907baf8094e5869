# Lockstep (doc/interfaces.md; stage_like_sim README "Lockstep"), on /simulator/step (latched): the simulated
# clock stands at `stamp`, and the consumers named in `consumers` (one stage) may handle this step now
# and answer on /simulator/step_done. Stages go in order, so a later stage reads what the earlier ones
# published for the same step; the clock moves on only after the last stage.
time stamp
uint8 stage
string[] consumers
bool scan            # a /scan stamped `stamp` was published with this step
bool odom            # /odom, tf odom -> base_link and /base_pose_ground_truth stamped `stamp` were published
uint32 timeouts      # watchdog expiries so far; a run with any is no longer reproducible
# Every consumer's newest answer as the simulator had it when it released this stage.
explore_msgs/LockstepDone[] done
