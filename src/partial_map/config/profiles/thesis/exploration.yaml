# profile:=thesis: every frontier of Algorithm 2 (thesis §4.2.1) above frontier_min_size is a goal.
min_frontier_size: 0.0
drop_unreachable_frontiers: false
min_visible_unknown: 0.0
gain_normalization_floor: 0.0   # Eq. 4.3 as printed: i / i_max
pickup_detour: -1.0             # off: the strategy's choice is the goal
pickup_detour_fraction: 0.0
pickup_max_visible_unknown: 0.0
