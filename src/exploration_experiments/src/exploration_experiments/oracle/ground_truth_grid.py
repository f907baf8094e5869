"""The full map of a world (for the oracle and the wall-time estimate): a free/blocked grid in the
world frame, y up, from a Stage .world (its floorplan bitmap) or a map_server .yaml."""
import math
import os
from dataclasses import dataclass

import cv2
import numpy as np
import yaml

from exploration_experiments.oracle.stage_world import WorldFormatError, load_stage_world


@dataclass
class GroundTruthGrid:
    free: np.ndarray            # bool (rows, cols); row 0 is the bottom (y up, REP 103)
    resolution: float           # metres per cell
    origin: tuple               # world (x, y) of the bottom-left corner of cell (0, 0)
    start: tuple = None         # (x, y, yaw) world frame, None when the file does not say
    laser_range: float = 10.0

    def cell(self, x, y):
        return (int(math.floor((y - self.origin[1]) / self.resolution)),
                int(math.floor((x - self.origin[0]) / self.resolution)))

    def point(self, row, col):
        return (self.origin[0] + (col + 0.5) * self.resolution, self.origin[1] + (row + 0.5) * self.resolution)

    @property
    def free_area_m2(self):
        return float(self.free.sum()) * self.resolution ** 2


def classify_image(path, negate=0, occupied_thresh=0.65, free_thresh=0.196):
    """map_server's trinary rule: p = (255 - v) / 255 (negate flips); free if p < free_thresh.

    Returns the free mask with row 0 at the image bottom.
    """
    image = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if image is None:
        raise WorldFormatError("cannot read image %s" % path)
    if image.dtype != np.uint8:
        image = (image.astype(np.float64) / np.iinfo(image.dtype).max * 255).astype(np.uint8)
    if image.ndim == 3:
        gray = image[:, :, :3].mean(axis=2)      # map_server averages the colour channels
        if image.shape[2] == 4:
            gray = np.where(image[:, :, 3] == 0, 255.0, gray)   # transparent pixels are free in Stage
    else:
        gray = image.astype(np.float64)
    p = gray / 255.0 if negate else (255.0 - gray) / 255.0
    if not (p < free_thresh).any():
        raise WorldFormatError("%s has no free pixel" % path)
    return np.flipud(p < free_thresh)


def coarsen(free, resolution, target):
    """Block-reduce to about `target` m/cell: a coarse cell is free only if all its pixels are free."""
    factor = int(round(target / resolution))
    if factor < 2:
        return free, resolution
    rows, cols = (free.shape[0] // factor) * factor, (free.shape[1] // factor) * factor
    blocks = free[:rows, :cols].reshape(rows // factor, factor, cols // factor, factor)
    return blocks.all(axis=(1, 3)), resolution * factor


def load_ground_truth(path, target_resolution=0.1):
    """GroundTruthGrid of a .world or .yaml; WorldFormatError with a one-line reason on bad input."""
    if path.endswith(".yaml"):
        try:
            with open(path) as handle:
                spec = yaml.safe_load(handle)
        except (OSError, yaml.YAMLError) as error:
            raise WorldFormatError("cannot read %s: %s" % (path, error))
        if not isinstance(spec, dict) or "image" not in spec or "resolution" not in spec:
            raise WorldFormatError("%s: a map_server YAML needs image and resolution" % path)
        image = os.path.join(os.path.dirname(os.path.abspath(path)), str(spec["image"]))
        free = classify_image(image, int(spec.get("negate", 0)), float(spec.get("occupied_thresh", 0.65)),
                              float(spec.get("free_thresh", 0.196)))
        origin = spec.get("origin", [0.0, 0.0, 0.0])
        resolution = float(spec["resolution"])
        start, laser_range = None, 10.0
        sibling = os.path.splitext(path)[0] + ".world"
        if os.path.isfile(sibling):   # a bundled world's YAML: its .world knows the robot
            world = load_stage_world(sibling)
            start, laser_range = world.robot_pose, world.laser_range
        free, resolution = coarsen(free, resolution, target_resolution)
        return GroundTruthGrid(free, resolution, (float(origin[0]), float(origin[1])), start, laser_range)
    if path.endswith(".world"):
        world = load_stage_world(path)
        free = classify_image(world.bitmap)
        resolution = world.size[0] / free.shape[1]
        if abs(world.size[1] / free.shape[0] - resolution) > 1e-6 * max(1.0, resolution) + 1e-9:
            # Stage stretches the bitmap to the size; keep square cells by taking the finer axis.
            resolution = min(resolution, world.size[1] / free.shape[0])
        free, resolution = coarsen(free, resolution, target_resolution)
        return GroundTruthGrid(free, resolution, world.origin, world.robot_pose, world.laser_range)
    raise WorldFormatError("%s: expected a .world or .yaml file" % path)
