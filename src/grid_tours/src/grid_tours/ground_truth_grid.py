"""The full map of a world: a free/blocked grid in the world frame, y up, from a Stage .world (its floorplan
bitmap) or a map_server .yaml (the harness's oracle, wall-time estimate and reports), or from the grid the
simulator serves on /simulator/ground_truth (evaluate_slam)."""
import math
import os
from dataclasses import dataclass

import numpy as np
from map_formats import MapFormatError, map_server
from map_formats.stage_world import WorldFormatError, load_stage_world, obstacle_mask


@dataclass
class GroundTruthGrid:
    free: np.ndarray            # bool (rows, cols); row 0 is the bottom (y up, REP 103)
    resolution: float           # metres per cell
    origin: tuple               # world (x, y) of the bottom-left corner of cell (0, 0)
    start: tuple = None         # (x, y, yaw) world frame, None when the file does not say
    laser_range: float = 10.0
    obstacle: np.ndarray = None  # bool, the walls, when the source tells them from free-but-unreachable cells

    @classmethod
    def from_served(cls, values, resolution, origin):
        """The simulator's /simulator/ground_truth convention (rows bottom-up): 0 free and reachable, 100
        obstacle, -1 free but unreachable; `free` is the reachable part."""
        values = np.asarray(values)
        return cls(values == 0, float(resolution), (float(origin[0]), float(origin[1])), obstacle=values == 100)

    def cell(self, x, y):
        return (int(math.floor((y - self.origin[1]) / self.resolution)),
                int(math.floor((x - self.origin[0]) / self.resolution)))

    def point(self, row, col):
        return (self.origin[0] + (col + 0.5) * self.resolution, self.origin[1] + (row + 0.5) * self.resolution)

    @property
    def free_area_m2(self):
        return float(self.free.sum()) * self.resolution ** 2


def coarsen(free, resolution, target):
    """Block-reduce to about `target` m/cell: a coarse cell is free only if all its pixels are free."""
    factor = int(round(target / resolution))
    if factor < 2:
        return free, resolution
    rows, cols = (free.shape[0] // factor) * factor, (free.shape[1] // factor) * factor
    blocks = free[:rows, :cols].reshape(rows // factor, factor, cols // factor, factor)
    return blocks.all(axis=(1, 3)), resolution * factor


def load_ground_truth(path, target_resolution=0.1):
    """GroundTruthGrid of a .world or .yaml; WorldFormatError with a one-line reason on bad input.

    Both files are read by map_formats, with each format's own pixel rule: map_server's trinary rule
    for a YAML map (unknown counts as blocked), Stage's for a world's floorplan bitmap, so the grid is
    the one the simulator builds from the same file.
    """
    if path.endswith(".yaml"):
        try:
            meta, occupancy = map_server.load(path)
        except MapFormatError as error:
            raise WorldFormatError(str(error))
        free = occupancy == map_server.FREE
        resolution, origin = meta.resolution, meta.origin[:2]
        start, laser_range = None, 10.0
        sibling = os.path.splitext(path)[0] + ".world"
        if os.path.isfile(sibling):   # a bundled world's YAML: its .world knows the robot
            world = load_stage_world(sibling)
            start, laser_range = world.robot_pose, world.laser_range
    elif path.endswith(".world"):
        world = load_stage_world(path)
        try:
            free = ~obstacle_mask(world.bitmap)
        except MapFormatError as error:
            raise WorldFormatError("%s: %s" % (path, error))
        resolution = world.size[0] / free.shape[1]
        if abs(world.size[1] / free.shape[0] - resolution) > 1e-6 * max(1.0, resolution) + 1e-9:
            # Stage stretches the bitmap to the size; keep square cells by taking the finer axis.
            resolution = min(resolution, world.size[1] / free.shape[0])
        origin, start, laser_range = world.origin, world.robot_pose, world.laser_range
    else:
        raise WorldFormatError("%s: expected a .world or .yaml file" % path)
    if not free.any():
        raise WorldFormatError("%s has no free pixel" % path)
    free, resolution = coarsen(free, resolution, target_resolution)
    return GroundTruthGrid(free, resolution, (float(origin[0]), float(origin[1])), start, laser_range)
