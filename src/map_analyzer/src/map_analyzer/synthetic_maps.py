"""Synthetic floor plans with ground truth, for tests and benchmarks.

A plan is a set of room polygons (free space, world metres) and door rectangles; walls are
the rooms' borders, `wall` thick. It is rendered to an occupancy grid (row 0 at the bottom,
like nav_msgs/OccupancyGrid) at any rotation, optionally with gmapping-like noise (broken
walls, speckle, walls a cell thicker or thinner), together with the room label image.
`explore_mask` imitates a partial exploration (the part of the free space nearest to a start
cell, plus the walls bordering it).
"""
from collections import deque
from dataclasses import dataclass, field

import cv2
import numpy as np
import shapely
from shapely import affinity
from shapely.geometry import box


@dataclass
class FloorPlan:
    rooms: list                      # shapely Polygons (room interiors incl. half walls)
    doors: list = field(default_factory=list)
    wall: float = 0.2


def corridor_office(n_per_side=4, room_w=4.0, room_d=5.0, corridor=2.0, door=0.9, wall=0.2):
    """One corridor along x with n rooms on each side, each with a door on the corridor."""
    length = n_per_side * room_w
    rooms = [box(0, room_d, length, room_d + corridor)]  # corridor is room 1
    doors = []
    for side in (0, 1):
        y0 = 0 if side == 0 else room_d + corridor
        for k in range(n_per_side):
            rooms.append(box(k * room_w, y0, (k + 1) * room_w, y0 + room_d))
            cx = k * room_w + room_w / 2
            yd = room_d if side == 0 else room_d + corridor
            doors.append(box(cx - door / 2, yd - wall, cx + door / 2, yd + wall))
    return FloorPlan(rooms, doors, wall)


def grid_office(nx, ny, room_w=6.0, room_d=5.0, corridor=2.4, door=1.0, wall=0.2):
    """Blocks of corridor_office stacked: ny corridors, 2*nx rooms each, linked by a spine."""
    rooms, doors = [], []
    block_h = 2 * room_d + corridor
    spine_w = corridor
    for j in range(ny):
        b = corridor_office(nx, room_w, room_d, corridor, door, wall)
        dy = j * (block_h + wall)
        for r in b.rooms:
            rooms.append(affinity.translate(r, spine_w, dy))
        for d in b.doors:
            doors.append(affinity.translate(d, spine_w, dy))
        # Corridor to spine opening.
        yc = dy + room_d + corridor / 2
        doors.append(box(spine_w - wall, yc - door / 2, spine_w + wall, yc + door / 2))
    total_h = ny * block_h + (ny - 1) * wall
    rooms.insert(0, box(0, 0, spine_w, total_h))
    return FloorPlan(rooms, doors, wall)


def _fill(canvas, geom, value, res, shift_xy, outline=False):
    for g in getattr(geom, "geoms", [geom]):
        if g.is_empty or g.geom_type != "Polygon":
            continue
        ext = (np.asarray(g.exterior.coords) - shift_xy) / res * 16.0 - 8.0
        cv2.fillPoly(canvas, [np.round(ext).astype(np.int32)], value, shift=4)
        for hole in g.interiors:
            h = (np.asarray(hole.coords) - shift_xy) / res * 16.0 - 8.0
            cv2.fillPoly(canvas, [np.round(h).astype(np.int32)], 0, shift=4)
        if outline:
            # fillPoly includes boundary pixels, so filling the holes eats into a thin wall band
            # and leaves it dotted; redrawing every ring keeps the band connected.
            for ring in [g.exterior] + list(g.interiors):
                r = (np.asarray(ring.coords) - shift_xy) / res * 16.0 - 8.0
                cv2.polylines(canvas, [np.round(r).astype(np.int32)], True, value, 1, cv2.LINE_8, shift=4)


def render(plan, res=0.1, rotation_deg=0.0, margin=1.0):
    """Return (occupancy int8 (H, W), labels int32 (H, W), rooms as rotated polygons in grid metres)."""
    allrooms = shapely.union_all(plan.rooms)
    centre = allrooms.centroid
    rot = lambda g: affinity.rotate(g, rotation_deg, origin=centre)
    rooms = [rot(r) for r in plan.rooms]
    doors = [rot(d) for d in plan.doors]
    outline = rot(allrooms.buffer(plan.wall / 2, join_style="mitre"))
    xmin, ymin, xmax, ymax = outline.bounds
    shift = np.array([xmin - margin, ymin - margin])
    w = int(np.ceil((xmax - xmin + 2 * margin) / res))
    h = int(np.ceil((ymax - ymin + 2 * margin) / res))
    occ = np.zeros((h, w), dtype=np.uint8)       # 0 unknown, 1 wall, 2 free
    lab = np.zeros((h, w), dtype=np.int32)
    tmp = np.zeros((h, w), dtype=np.uint8)
    inners = [r.buffer(-plan.wall / 2, join_style="mitre") for r in rooms]
    walls = shapely.difference(outline, shapely.union_all(inners + doors))
    for k, inner in enumerate(inners, start=1):
        tmp[:] = 0
        _fill(tmp, inner, 1, res, shift)
        occ[tmp > 0] = 2
        lab[tmp > 0] = k
    for d in doors:
        tmp[:] = 0
        _fill(tmp, shapely.intersection(d, outline), 1, res, shift)
        occ[tmp > 0] = 2
    # Walls last, as one polygon, so a thin rotated wall stays a connected band of cells.
    tmp[:] = 0
    _fill(tmp, walls, 1, res, shift, outline=True)
    occ[tmp > 0] = 1
    lab[tmp > 0] = 0
    data = np.full((h, w), -1, dtype=np.int8)
    data[occ == 1] = 100
    data[occ == 2] = 0
    moved = [affinity.translate(r, -shift[0], -shift[1]) for r in rooms]
    return data, lab, moved


def add_gmapping_noise(data, rng, broken=0.08, speckle=0.002, jitter=0.3):
    """Broken walls (runs of wall cells become unknown), speckle in free space, ragged walls."""
    out = data.copy()
    wall = out == 100
    free = out == 0
    # Ragged walls: some wall cells next to free space grow by one cell, some shrink.
    grow = cv2.dilate(wall.astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool) & free
    out[grow & (rng.random(out.shape) < jitter * 0.5)] = 100
    # Broken walls: short gaps of 1-3 cells along walls.
    ys, xs = np.nonzero(wall)
    n_gaps = int(broken * ys.size / 4)
    pick = rng.choice(ys.size, size=min(n_gaps, ys.size), replace=False) if ys.size else []
    for i in pick:
        r = int(rng.integers(1, 3))
        out[max(0, ys[i] - r):ys[i] + r, max(0, xs[i] - r):xs[i] + r][
            data[max(0, ys[i] - r):ys[i] + r, max(0, xs[i] - r):xs[i] + r] == 100] = -1
    # Speckle: isolated occupied cells in free space, and unknown holes.
    sp = free & (rng.random(out.shape) < speckle)
    out[sp] = 100
    holes = free & (rng.random(out.shape) < speckle)
    out[holes] = -1
    return out


def add_furniture(data, labels, rng, n, res, size=(0.4, 1.4), clearance=0.6, first_room=2):
    """Up to `n` free-standing boxes (desks, cupboards) at random angles inside the rooms with
    label >= first_room (room 1 of corridor_office is the corridor), at least `clearance` from
    the walls and from each other; returns the grid with the boxes as walls."""
    out = data.copy()
    taken = np.zeros(data.shape, np.uint8)
    rooms = np.unique(labels[labels >= first_room])
    c = max(1, int(round(clearance / res)))
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * c + 1, 2 * c + 1))
    for _ in range(n):
        k = rng.choice(rooms)
        inner = cv2.erode((labels == k).astype(np.uint8), kernel) > 0
        rr, cc = np.nonzero(inner & (taken == 0))
        if rr.size == 0:
            continue
        i = rng.integers(rr.size)
        w, h = rng.uniform(*size), rng.uniform(size[0], min(size[1], 0.8))
        pts = cv2.boxPoints(((float(cc[i]), float(rr[i])), (w / res, h / res), float(rng.uniform(0, 180))))
        m = np.zeros(data.shape, np.uint8)
        cv2.fillPoly(m, [np.round(pts).astype(np.int32)], 1)
        m = m > 0
        if (m & ~inner).any() or (m & (taken > 0)).any():
            continue
        out[m] = 100
        taken |= cv2.dilate(m.astype(np.uint8), kernel)
    return out


def bfs_order(data, start_rc):
    """Free cells reachable from start_rc (4-connected), in breadth-first order: (rows, cols)."""
    free = data == 0
    h, w = data.shape
    r0, c0 = start_rc
    if not free[r0, c0]:
        raise ValueError("start cell is not free")
    seen = np.zeros_like(free)
    seen[r0, c0] = True
    order = [(r0, c0)]
    q = deque(order)
    while q:
        r, c = q.popleft()
        for rr, cc in ((r + 1, c), (r - 1, c), (r, c + 1), (r, c - 1)):
            if 0 <= rr < h and 0 <= cc < w and free[rr, cc] and not seen[rr, cc]:
                seen[rr, cc] = True
                order.append((rr, cc))
                q.append((rr, cc))
    arr = np.array(order)
    return arr[:, 0], arr[:, 1]


def explore_mask(data, start_rc, fraction, wall_reach=2, order=None):
    """Keep the `fraction` of the free cells reachable from `start_rc` that are nearest to it
    (breadth-first), plus the walls within `wall_reach` cells of them; the rest is unknown."""
    rows, cols = bfs_order(data, start_rc) if order is None else order
    n = int(round(fraction * rows.size))
    known_free = np.zeros(data.shape, bool)
    known_free[rows[:n], cols[:n]] = True
    k = 2 * wall_reach + 1
    near = cv2.dilate(known_free.astype(np.uint8), np.ones((k, k), np.uint8)).astype(bool)
    out = np.full_like(data, -1)
    out[known_free] = 0
    out[near & (data == 100)] = 100
    return out
