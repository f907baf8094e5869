"""Walls between regions and the doors that connect every room to the corridors.

Every pair of touching regions gets a wall on each straight piece of their shared
boundary (corridor pieces of one building are open to each other). Doors form a
spanning tree from the corridors: a room facing a corridor opens onto it; a room
behind other rooms opens onto an already-connected neighbour (thesis §6.1.1,
"rooms behind rooms"). Door widths are drawn in [0.9, 1.5] m and kept clear of
wall junctions, so the 0.4 m robot always fits with more than 0.3 m to spare.
"""
import math
from typing import Dict, List, Tuple

import numpy as np
from shapely import STRtree
from shapely.geometry import LineString
from shapely.ops import linemerge

from .floor_plan import CORRIDOR, HALL, Door, Region, Wall

DOOR_MIN, DOOR_MAX = 0.9, 1.5
EXTERIOR_THICKNESS = 0.3
JUNCTION_MARGIN = 0.45  # door edge to the end of its wall segment [m]: clears crossing walls


def _lines(geom) -> List[LineString]:
    if geom.is_empty:
        return []
    if geom.geom_type == "LineString":
        return [geom]
    if geom.geom_type in ("MultiLineString", "GeometryCollection"):
        return [line for g in geom.geoms for line in _lines(g)]
    return []


def straight_segments(geom, min_length: float = 0.05) -> List[Tuple[Tuple[float, float], Tuple[float, float]]]:
    """Maximal straight pieces of a (multi)line boundary, as point pairs."""
    lines = _lines(geom)
    if not lines:
        return []
    merged = linemerge(lines)
    out = []
    for line in getattr(merged, "geoms", [merged]):
        coords = list(line.simplify(0.005).coords)
        for p, q in zip(coords[:-1], coords[1:]):
            if math.dist(p, q) >= min_length:
                out.append((tuple(p), tuple(q)))
    return out


def shared_segments(a: Region, b: Region):
    inter = a.polygon.boundary.intersection(b.polygon.boundary)
    return straight_segments(inter)


def adjacency(regions: List[Region]) -> Dict[Tuple[int, int], list]:
    """Straight shared-boundary pieces of every touching pair (ids ordered)."""
    tree = STRtree([r.polygon for r in regions])
    adj = {}
    for i, a in enumerate(regions):
        for j in tree.query(a.polygon.buffer(0.01)):
            if j <= i:
                continue
            b = regions[int(j)]
            segs = shared_segments(a, b)
            if sum(math.dist(p, q) for p, q in segs) > 0.3:
                adj[(a.id, b.id) if a.id < b.id else (b.id, a.id)] = segs
    return adj


def is_open(a: Region, b: Region) -> bool:
    return a.kind == CORRIDOR and b.kind == CORRIDOR


def pair_thickness(a: Region, b: Region, rng: np.random.Generator) -> float:
    if CORRIDOR in (a.kind, b.kind) or HALL in (a.kind, b.kind):
        return float(rng.choice([0.15, 0.2, 0.25]))
    return float(rng.choice([0.1, 0.15, 0.2]))


def make_door(seg, thickness: float, between, rng: np.random.Generator):
    """A door on segment ``seg`` or None when the segment is too short for the narrowest door."""
    (px, py), (qx, qy) = seg
    length = math.hypot(qx - px, qy - py)
    room = length - 2.0 * JUNCTION_MARGIN
    if room < DOOR_MIN:
        return None
    width = round(rng.uniform(DOOR_MIN, min(DOOR_MAX, room)) / 0.05) * 0.05
    width = min(max(width, DOOR_MIN), room)
    lo = JUNCTION_MARGIN + width / 2.0
    s = rng.uniform(lo, length - lo) if length - lo > lo else length / 2.0
    ux, uy = (qx - px) / length, (qy - py) / length
    return Door((px + ux * s, py + uy * s), (ux, uy), width, thickness, between)


def longest(segs):
    return max(segs, key=lambda s: math.dist(*s)) if segs else None


def place_walls_and_doors(regions: List[Region], rng: np.random.Generator, extra_door_prob: float = 0.1):
    """Walls for every non-open shared boundary and the exterior; doors connecting all regions.

    Returns (walls, doors, orphans): orphans are ids no door could reach (the caller merges them).
    """
    by_id = {r.id: r for r in regions}
    adj = adjacency(regions)
    thickness = {pair: pair_thickness(by_id[pair[0]], by_id[pair[1]], rng) for pair in sorted(adj)}
    neighbours: Dict[int, List[int]] = {r.id: [] for r in regions}
    for a, b in adj:
        neighbours[a].append(b)
        neighbours[b].append(a)

    def key(a, b):
        return (a, b) if a < b else (b, a)

    connected = {r.id for r in regions if r.kind == CORRIDOR}
    doors: List[Door] = []
    door_pairs = set()

    def try_door(a, b):
        pair = key(a, b)
        if pair in door_pairs:
            return False
        seg = longest(adj[pair])
        door = make_door(seg, thickness[pair], pair, rng) if seg else None
        if door is None:
            return False
        doors.append(door)
        door_pairs.add(pair)
        return True

    # 1. Rooms facing a corridor open onto the corridor with the longest shared wall.
    for r in regions:
        if r.id in connected:
            continue
        corrs = [n for n in neighbours[r.id] if by_id[n].kind == CORRIDOR]
        corrs.sort(key=lambda n: -max(math.dist(*s) for s in adj[key(r.id, n)]))
        for c in corrs:
            if try_door(r.id, c):
                connected.add(r.id)
                break
        # Halls are big: a second door onto a corridor when the wall is long enough.
        if r.kind == HALL and r.id in connected:
            for c in corrs:
                seg = longest(adj[key(r.id, c)])
                if key(r.id, c) not in door_pairs and math.dist(*seg) > 6.0:
                    try_door(r.id, c)
                    break
    # 2. Rooms behind rooms open onto a connected neighbour, layer by layer.
    grew = True
    while grew:
        grew = False
        for r in regions:
            if r.id in connected:
                continue
            cand = [n for n in neighbours[r.id] if n in connected]
            cand.sort(key=lambda n: (by_id[n].kind == CORRIDOR, -max(math.dist(*s) for s in adj[key(r.id, n)])))
            for n in cand:
                if try_door(r.id, n):
                    connected.add(r.id)
                    grew = True
                    break
    # 3. A few extra doors between neighbouring rooms (alternative routes, as in real offices).
    for pair in sorted(adj):
        a, b = by_id[pair[0]], by_id[pair[1]]
        if pair not in door_pairs and not is_open(a, b) and rng.random() < extra_door_prob:
            try_door(*pair)

    walls = []
    for pair in sorted(adj):
        a, b = by_id[pair[0]], by_id[pair[1]]
        if is_open(a, b):
            continue
        for p, q in adj[pair]:
            walls.append(Wall(LineString([p, q]), thickness[pair], pair))
    walls += exterior_walls(regions)
    orphans = [r.id for r in regions if r.id not in connected]
    return walls, doors, orphans


def exterior_walls(regions: List[Region]) -> List[Wall]:
    """The building's outline (and courtyard outlines) as thick exterior walls."""
    from shapely.ops import unary_union
    outline = unary_union([r.polygon for r in regions]).boundary
    walls = []
    for r in regions:
        for p, q in straight_segments(r.polygon.boundary.intersection(outline)):
            walls.append(Wall(LineString([p, q]), EXTERIOR_THICKNESS, (r.id, 0)))
    return walls
