# Progress of one exploration run, published by the navigator.
Header header
# exploring | computing_goal | paused (explore/resume false) | returning (~return_to_start) | finished
string state
string strategy
# Free cells of the reachable ground truth known in /map [%].
float64 explored_pct
# Ground-truth path length travelled [m].
float64 distance_m
uint32 goals_selected
uint32 goals_failed
uint32 layout_calls
uint32 fallbacks
# Empty while running; no_frontiers | early_stop | time_limit | crashed.
string termination
