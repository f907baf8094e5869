"""Checks a world must pass before it is written or bundled (the issue's acceptance tests).

Each check returns human-readable problems; an empty list means the world is sound:
start pose in free space with room for the robot, outer wall on all four image borders,
labels only on free pixels and inside their own polygons, every room reachable by the
robot disc from the start, every door clear by more than the robot's diameter + 0.3 m.
"""
from typing import List

import numpy as np
from scipy import ndimage
from shapely.geometry import Point, Polygon

from .free_space import footprint_reachable, reachable_mask

ROBOT_RADIUS = 0.2
DOOR_CLEARANCE = 2 * ROBOT_RADIUS + 0.3  # the issue: doors wider than the robot's diameter + 0.3 m


def check_borders(world) -> List[str]:
    wall = world.bitmap < 128
    sides = {"top": wall[0].any(), "bottom": wall[-1].any(), "left": wall[:, 0].any(), "right": wall[:, -1].any()}
    return ["no wall pixel on the %s image border (Stage would rescale the map)" % k for k, v in sides.items() if not v]


def check_start(world, robot_radius: float = ROBOT_RADIUS) -> List[str]:
    r, c = world.start_pixel()
    h, w = world.bitmap.shape
    if not (0 <= r < h and 0 <= c < w):
        return ["start pose %s is outside the image" % (world.start_pose,)]
    if not world.free[r, c]:
        return ["start pose %s is inside a wall" % (world.start_pose,)]
    clearance = ndimage.distance_transform_edt(world.free)[r, c] * world.resolution
    if clearance <= robot_radius:
        return ["start pose %s has %.2f m clearance, less than the robot radius" % (world.start_pose, clearance)]
    return []


def check_labels(world) -> List[str]:
    problems = []
    if world.labels.shape != world.bitmap.shape:
        return ["label image %s and bitmap %s differ in size" % (world.labels.shape, world.bitmap.shape)]
    on_wall = int(((world.labels > 0) & ~world.free).sum())
    if on_wall:
        problems.append("%d labelled pixels are walls" % on_wall)
    ids = {int(r["id"]) for r in world.rooms}
    stray = sorted(set(np.unique(world.labels).tolist()) - ids - {0})
    if stray:
        problems.append("label values %s have no room in the JSON" % stray[:10])
    boxes = ndimage.find_objects(world.labels.astype(np.int32))
    h = world.bitmap.shape[0]
    for room in world.rooms:
        k = int(room["id"])
        window = boxes[k - 1] if 0 < k <= len(boxes) else None
        if window is None:
            problems.append("room %d has no pixel in the label image" % k)
            continue
        ys, xs = np.nonzero(world.labels[window] == k)
        ys, xs = ys + window[0].start, xs + window[1].start
        # Alignment: the label pixels' centres must lie in (or within a pixel of) the room polygon.
        poly = Polygon(room["polygon"]).buffer(world.resolution * 1.5)
        pick = np.linspace(0, len(xs) - 1, min(len(xs), 50)).astype(int)
        outside = sum(1 for i in pick if not poly.contains(Point(
            world.origin[0] + (xs[i] + 0.5) * world.resolution,
            world.origin[1] + (h - ys[i] - 0.5) * world.resolution)))
        if outside:
            problems.append("room %d: %d of %d sampled label pixels lie outside its polygon" % (
                k, outside, len(pick)))
    return problems


def check_reachability(world, robot_radius: float = ROBOT_RADIUS) -> List[str]:
    reach = footprint_reachable(world.free, world.start_pixel(), world.resolution, robot_radius)
    reached = set(np.unique(world.labels[reach]).tolist())
    return ["room %d (%s) is not reachable from the start by the robot" % (r["id"], r["kind"])
            for r in world.rooms if int(r["id"]) not in reached]


def door_clear_width(world, door, free=None) -> float:
    """Free run [m] through the door centre along the wall, measured on the bitmap."""
    free = world.free if free is None else free
    (cx, cy), (ux, uy) = door["center"], door["direction"]
    step = world.resolution / 2.0
    total = 0.0
    for sign in (1, -1):
        s = 0.0
        while s < 5.0:
            r, c = world.world_to_pixel(cx + sign * ux * s, cy + sign * uy * s)
            if not (0 <= r < world.bitmap.shape[0] and 0 <= c < world.bitmap.shape[1]) or not free[r, c]:
                break
            s += step
        total += s
    return total


def check_doors(world, min_width: float = DOOR_CLEARANCE) -> List[str]:
    problems, free = [], world.free
    for k, d in enumerate(world.meta.get("doors", [])):
        width = door_clear_width(world, d, free)
        if width <= min_width:
            problems.append("door %d at (%.2f, %.2f) is %.2f m clear, not more than %.2f m" % (
                k, d["center"][0], d["center"][1], width, min_width))
    return problems


def check_free_area(world, target_m2: float, tolerance: float = 0.10) -> List[str]:
    area = float(reachable_mask(world.free, world.start_pixel()).sum()) * world.resolution ** 2
    if abs(area - target_m2) > tolerance * target_m2:
        return ["free area %.0f m2 is not within %.0f %% of %.0f m2" % (area, 100 * tolerance, target_m2)]
    return []


def validate(world, target_m2: float = None) -> List[str]:
    problems = check_borders(world) + check_start(world) + check_labels(world)
    if not problems:
        problems += check_reachability(world) + check_doors(world)
    if target_m2:
        problems += check_free_area(world, target_m2)
    return problems
