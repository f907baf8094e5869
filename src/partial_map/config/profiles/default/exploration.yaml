# profile:=default (launch/explore.launch): the frontier rules of frontier_rules.h, chosen once for
# every world from doc/measurements/2026-12-18-exploration-tail.md (env01 and env06, nbv); each key is in doc/exploration_node.md.
min_frontier_size: 0.3           # m (explore_lite's min_frontier_size): the old 3 cells at 0.1 m, now in metres
drop_unreachable_frontiers: true # the robot's disc cannot get there through known free space
min_visible_unknown: 0.5         # m^2 visible from the goal: below it, goals added 0.1 % explored in 2300 s
gain_normalization_floor: 10.0   # m^2 (Eq. 4.3 divides by max(i_max, this)): after 95 % explored every gain was below 10 m^2, before it the best was above 20 m^2
# On-the-way pickup off: with detour 1 m + 0.2 x the way (and with only frontiers seeing < 10 m^2), nbv
# ended sooner on most worlds but reached 95 % later on every one (doc/measurements/2026-12-18-exploration-tail.md
# section 5). pickup_detour: 1.0 with the two keys below is the setting measured there.
pickup_detour: -1.0
pickup_detour_fraction: 0.2
pickup_max_visible_unknown: 10.0
