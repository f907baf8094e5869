"""Seeded generation of a building floor plan (thesis §6.1.1 environment classes).

- low: one corridor (straight or L) with one row of rooms on each side;
- medium: rooms behind rooms (two rows on at least one side), T / loop / L corridors;
- high: as medium plus halls, non-convex rooms and, optionally, oblique walls, chamfered
  corners and a rotated building.
The same parameters and seed always give the same plan (one numpy Generator, consumed
in a fixed order).
"""
import math
from dataclasses import asdict, dataclass
from typing import List, Tuple

import numpy as np
from shapely.geometry import Polygon, box
from shapely.ops import unary_union

from . import corridor_skeletons, irregular_rooms, plan_transforms
from .door_placement import place_walls_and_doors
from .floor_plan import CORRIDOR, HALL, ROOM, FloorPlan, Region
from .irregular_rooms import Cell
from .room_partition import clean, fill_rows, merge_small, polygons_of, shared_length, snap

COMPLEXITIES = ("low", "medium", "high")


@dataclass
class BuildingParams:
    complexity: str = "low"
    shape: str = "straight"               # corridor skeleton: straight, L, T, loop
    length: float = 40.0                  # total corridor length [m] (the size knob fitted to an area)
    corridor_width: Tuple[float, float] = (1.8, 2.6)
    room_depth: Tuple[float, float] = (4.5, 7.0)
    room_width: Tuple[float, float] = (3.0, 6.0)
    rows: Tuple[int, int] = (1, 1)        # rows of rooms below/left and above/right of the corridor
    center: str = "rooms"                 # loop only: the ring's inner remainder is "hall" or "courtyard"
    halls: int = 0
    nonconvex: int = 0
    oblique_prob: float = 0.0             # share of room-dividing cuts that are slanted
    chamfers: int = 0                     # building corners cut by an oblique outer wall
    rotation_deg: float = 0.0
    extra_door_prob: float = 0.1
    min_room_area: float = 7.0
    min_room_width: float = 2.0

    def to_dict(self):
        return asdict(self)


def _depths(rng: np.random.Generator, params: BuildingParams, n_rows: int) -> List[float]:
    return [snap(rng.uniform(*params.room_depth)) for _ in range(n_rows)]


def _start_pose(corridor: Tuple[float, float, float, float], axis: str) -> Tuple[float, float, float]:
    """Centre line of the first corridor, a quarter along it, looking along it."""
    x0, y0, x1, y1 = corridor
    if axis == "x":
        return (snap(x0 + 0.25 * (x1 - x0)), (y0 + y1) / 2.0, 0.0)
    return ((x0 + x1) / 2.0, snap(y0 + 0.25 * (y1 - y0)), math.pi / 2.0)


def _absorb_orphan(cells: List[Cell], n_corridors: int, orphan_id: int) -> None:
    """Merge a room no door could reach into its neighbour with the longest shared wall
    (or drop it when it touches nothing, e.g. a sliver left by a chamfer)."""
    ci = orphan_id - 1 - n_corridors  # regions are the corridors, then the cells in order
    best, best_len = None, 0.0
    for j, c in enumerate(cells):
        if j != ci:
            length = shared_length(c.polygon, cells[ci].polygon)
            if length > best_len:
                best, best_len = j, length
    if best is not None:
        union = clean(unary_union([cells[ci].polygon, cells[best].polygon]))
        if isinstance(union, Polygon):
            cells[best] = Cell(union.simplify(0.005), cells[best].row, cells[best].kind)
    del cells[ci]


def generate_plan(params: BuildingParams, seed: int) -> FloorPlan:
    """A complete floor plan (regions, walls, doors, start pose) for ``params`` and ``seed``."""
    if params.complexity not in COMPLEXITIES:
        raise ValueError("complexity must be one of %s, got %r" % (COMPLEXITIES, params.complexity))
    rng = np.random.default_rng(seed)
    width = snap(rng.uniform(*params.corridor_width))
    depths = (_depths(rng, params, params.rows[0]), _depths(rng, params, params.rows[1]))
    skeleton = corridor_skeletons.build(params.shape, params.length, width, depths)

    # Corridors: one ground-truth region per group, earlier groups win the overlaps.
    corridor_polys, claimed = [], Polygon()
    for g in sorted({c.group for c in skeleton.corridors}):
        union = clean(unary_union([box(*c.rect) for c in skeleton.corridors if c.group == g]))
        piece = clean(union.difference(claimed))
        claimed = clean(unary_union([claimed, union]))
        corridor_polys += [p for p in polygons_of(piece) if p.area > 1.0]

    rows, claimed = fill_rows(skeleton.rows, claimed, params.room_width[0], params.room_width[1], rng,
                              params.oblique_prob)
    cells = [Cell(p, row) for p, row in rows]
    if skeleton.inner_block is not None:
        rest = clean(box(*skeleton.inner_block).difference(claimed))
        for piece in polygons_of(rest):
            if params.center == "courtyard" and piece.area > 40.0:
                continue  # left outside the building: exterior walls surround it
            cells.append(Cell(piece, 2, HALL if params.center == "hall" and piece.area > 40.0 else ROOM))
    # Slivers merge into a neighbour; untouched cells keep their row and kind.
    merged = merge_small([c.polygon for c in cells], params.min_room_area, params.min_room_width)
    by_identity = {id(c.polygon): c for c in cells}
    cells = [by_identity.get(id(p), Cell(p, 0)) for p in merged]

    if params.complexity == "high":
        irregular_rooms.make_halls(cells, rng, params.halls)
        irregular_rooms.make_nonconvex(cells, rng, params.nonconvex)
    if params.chamfers:
        footprint = unary_union(corridor_polys + [c.polygon for c in cells])
        outline = Polygon(footprint.exterior) if isinstance(footprint, Polygon) else footprint.convex_hull
        cut = irregular_rooms.chamfer_corners(outline.simplify(0.01), rng, params.chamfers)
        cells = irregular_rooms.apply_cut(cells, cut)

    # Walls and doors; rooms no door can reach are merged into a neighbour and we retry.
    for _ in range(50):
        regions = [Region(i + 1, CORRIDOR, p) for i, p in enumerate(corridor_polys)]
        regions += [Region(len(regions) + k + 1, c.kind, c.polygon) for k, c in enumerate(cells)]
        door_rng = np.random.default_rng([seed, 7])
        walls, doors, orphans = place_walls_and_doors(regions, door_rng, params.extra_door_prob)
        if not orphans:
            break
        _absorb_orphan(cells, len(corridor_polys), orphans[0])
    else:
        raise RuntimeError("could not connect every room with doors (seed %d)" % seed)

    first = skeleton.corridors[0]
    plan = FloorPlan(regions, walls, doors, _start_pose(first.rect, first.axis), params.complexity,
                     {"params": params.to_dict(), "seed": seed, "corridor_width": width})
    if params.rotation_deg:
        plan = plan_transforms.rotate_building(plan, params.rotation_deg)
    return plan
