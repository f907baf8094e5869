# profile:=default (launch/explore.launch): goal handling chosen once for every world from
# doc/measurements/2026-12-18-exploration-tail.md; each key is in doc/navigator.md.
goal_frontier_slack: 0.1     # m: a goal set back farther than same_goal_radius keeps its frontier within that distance + this
preempt_confirmations: 2  # looks at distinct maps without the goal's frontier before it is preempted
progress_timeout: 30.0    # s (explore_lite's progress_timeout) without getting progress_distance closer
progress_distance: 0.5    # m
goal_timeout: 0.0         # s, none: a far goal the robot keeps driving to is not failed
