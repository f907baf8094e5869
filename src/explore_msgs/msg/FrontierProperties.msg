# What one frontier of a next_goal response is worth as a goal (partial_map frontier_properties.h):
# logged by the navigator with every goal decision, and the inputs of the frontier rules.
uint32 frontier_id
# Number of cells, and cells x resolution [m] (explore_lite's frontier size).
uint32 cells
float64 size_m
# Robot to candidate: straight line, and length of the cheapest costmap path [m] (-1 unreachable).
float64 straight_distance_m
float64 path_distance_m
# Distinct unknown cells 4-adjacent to the frontier, and the 4-connected unknown region they belong
# to, counted up to a cap (small: a pocket such as a cell missing from a mapped wall).
uint32 unknown_cells
uint32 unknown_pocket_cells
# Largest distance from one of its cells to an occupied cell [m] (capped just above the inflation radius).
float64 clearance_m
# The robot's disc can get to one of its cells through known free space.
bool footprint_reachable
# Unknown area visible from the candidate (one ray-cast view at laser range) [m^2]; negative = not computed.
float64 visible_unknown_m2
# Empty for a frontier that is kept; otherwise the rule that dropped it.
string dropped_reason
