# Lockstep (doc/interfaces.md; stage_like_sim README "Lockstep"): a consumer of the simulator is done with the
# step whose clock stood at `stamp`, on /simulator/step_done. `keys` / `values` (same length) say what
# it has published up to then, so the nodes that read it can wait until it has arrived:
#   cmd_vel         /cmd_vel messages published (the simulator moves on only when it has them all)
#   map_stamp       header.stamp of the newest /map, in ns (0: none yet)
#   goals_received  move_base goals accepted
#   goals_finished  of those, the ones that reached a terminal state (succeeded, aborted, preempted)
#   scans_dropped   /scan messages announced by the simulator that never reached grid_slam
string consumer
time stamp
string[] keys
uint64[] values
