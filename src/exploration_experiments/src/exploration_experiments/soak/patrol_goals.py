"""Goals for the soak's patrol once the exploration has ended: seeded random free cells of the map
far enough from any obstacle for the robot, so the stack keeps driving, mapping and planning for the
rest of the simulated time (an explored map has no frontier left to drive to)."""
import math

import numpy as np


def free_goal_cells(data, width, height, clearance_cells):
    """(col, row) of free cells (value 0) with no occupied or unknown cell within clearance_cells
    (a square window, from an integral image of the blocked cells)."""
    grid = np.asarray(data, dtype=np.int16).reshape(height, width)
    blocked = (grid != 0).astype(np.int32)
    c = int(clearance_cells)
    if height <= 2 * c or width <= 2 * c:
        return []
    integral = np.zeros((height + 1, width + 1), dtype=np.int64)
    integral[1:, 1:] = blocked.cumsum(0).cumsum(1)
    k = 2 * c + 1
    window = integral[k:, k:] - integral[:-k, k:] - integral[k:, :-k] + integral[:-k, :-k]
    rows, cols = np.nonzero(window == 0)
    return list(zip((cols + c).tolist(), (rows + c).tolist()))


def pick_goal(rng, cells, resolution, origin_xy, away_from_xy=None, min_distance_m=3.0):
    """A world (x, y) of a random cell, preferably min_distance_m from away_from_xy (the last goal):
    a patrol that crosses the building, not one that shuffles in place. None without cells."""
    if not cells:
        return None
    for _ in range(50):
        col, row = cells[rng.randrange(len(cells))]
        x = origin_xy[0] + (col + 0.5) * resolution
        y = origin_xy[1] + (row + 0.5) * resolution
        if away_from_xy is None or math.hypot(x - away_from_xy[0], y - away_from_xy[1]) >= min_distance_m:
            return x, y
    return x, y
