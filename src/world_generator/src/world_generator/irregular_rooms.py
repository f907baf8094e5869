"""Irregular rooms of the high-complexity class (thesis §6.1.1: "a very peculiar disposition
and structure of rooms"): large halls made of several neighbouring cells, non-convex
(L-shaped, stepped) rooms, and chamfered building corners that give oblique outer walls.
"""
import math
from typing import List

import numpy as np
from shapely.geometry import Polygon
from shapely.ops import unary_union

from .floor_plan import HALL, ROOM
from .room_partition import clean, polygons_of, shared_length


class Cell:
    """A room under construction: polygon, row index (0 = front) and kind."""

    def __init__(self, polygon: Polygon, row: int, kind: str = ROOM):
        self.polygon, self.row, self.kind = polygon, row, kind


def _merge(cells: List[Cell], members: List[int], kind: str):
    union = clean(unary_union([cells[i].polygon for i in members]))
    if not isinstance(union, Polygon) or len(union.interiors) > 0:
        return False
    keep = min(members)
    cells[keep] = Cell(union.simplify(0.005), min(cells[i].row for i in members), kind)
    for i in sorted(members, reverse=True):
        if i != keep:
            del cells[i]
    return True


def _neighbours(cells: List[Cell], i: int, min_shared: float) -> List[int]:
    return [j for j, c in enumerate(cells) if j != i and c.kind == ROOM and
            c.polygon.distance(cells[i].polygon) < 1e-6 and
            shared_length(c.polygon, cells[i].polygon) >= min_shared]


def make_halls(cells: List[Cell], rng: np.random.Generator, count: int, size=(3, 5), min_area=80.0) -> int:
    """Merge groups of neighbouring cells into ``count`` halls (often non-convex)."""
    made, attempts = 0, 0
    while made < count and attempts < 40 * max(count, 1):
        attempts += 1
        seeds = [i for i, c in enumerate(cells) if c.kind == ROOM and c.row == 0]
        if not seeds:
            break
        group = [int(rng.choice(seeds))]
        target = int(rng.integers(size[0], size[1] + 1))
        while len(group) < target:
            cand = sorted({j for i in group for j in _neighbours(cells, i, 2.0)} - set(group))
            if not cand:
                break
            group.append(int(rng.choice(cand)))
        area = sum(cells[i].polygon.area for i in group)
        if len(group) >= 2 and area >= min_area and _merge(cells, group, HALL):
            made += 1
    return made


def make_nonconvex(cells: List[Cell], rng: np.random.Generator, count: int) -> int:
    """Merge a room with a neighbour of another row when the union is non-convex (L or step)."""
    made, attempts = 0, 0
    while made < count and attempts < 40 * max(count, 1):
        attempts += 1
        rooms = [i for i, c in enumerate(cells) if c.kind == ROOM]
        if not rooms:
            break
        i = int(rng.choice(rooms))
        for j in _neighbours(cells, i, 1.5):
            if cells[j].row == cells[i].row:
                continue
            union = unary_union([cells[i].polygon, cells[j].polygon])
            if union.convex_hull.area - union.area > 3.0 and union.area < 90.0:
                if _merge(cells, [i, j], ROOM):
                    made += 1
                break
    return made


def chamfer_corners(footprint: Polygon, rng: np.random.Generator, count: int,
                    leg=(3.0, 6.0)) -> Polygon:
    """Cut ``count`` convex corners of the footprint with 45-degree-ish oblique outer walls.

    Returns the triangle union to subtract from every region.
    """
    ring = list(footprint.exterior.coords)[:-1]
    corners = []
    for k, p in enumerate(ring):
        a, b = ring[k - 1], ring[(k + 1) % len(ring)]
        cross = (p[0] - a[0]) * (b[1] - p[1]) - (p[1] - a[1]) * (b[0] - p[0])
        if (cross > 0) == footprint.exterior.is_ccw and abs(cross) > 1e-9:
            corners.append((a, p, b))
    rng.shuffle(corners)
    cuts = []
    for a, p, b in corners[:count]:
        l1, l2 = (round(rng.uniform(*leg) / 0.05) * 0.05 for _ in range(2))
        da, db = math.dist(a, p), math.dist(p, b)
        l1, l2 = min(l1, da / 3.0), min(l2, db / 3.0)
        pa = (p[0] + (a[0] - p[0]) * l1 / da, p[1] + (a[1] - p[1]) * l1 / da)
        pb = (p[0] + (b[0] - p[0]) * l2 / db, p[1] + (b[1] - p[1]) * l2 / db)
        cuts.append(Polygon([p, pa, pb]))
    return unary_union(cuts) if cuts else Polygon()


def apply_cut(cells: List[Cell], cut) -> List[Cell]:
    if cut.is_empty:
        return cells
    out = []
    for c in cells:
        for piece in polygons_of(clean(c.polygon.difference(cut))):
            if piece.area > 1.0:
                out.append(Cell(piece, c.row, c.kind))
    return out
