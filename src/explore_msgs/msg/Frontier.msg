# A frontier (thesis §4.2.1, Algorithm 2): a 4-connected group of edge cells
# (free cells 4-adjacent to unknown) reachable from the robot's cell.
uint32 id
# Cell centres in the map frame [m] (z = 0).
geometry_msgs/Point[] cells
# Candidate location (thesis §4.2.2, Algorithm 3): the cell that splits the
# frontier into two halves of equal length, map frame [m].
geometry_msgs/Point candidate
