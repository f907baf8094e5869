"""Corridor skeletons of a building: straight, L, T and loop corridors with their room rows.

A skeleton is the list of corridor rectangles plus, for every side of every
corridor, rows of rooms (row 0 touches the corridor, row 1 lies behind it: the
"rooms behind rooms" of the thesis's medium-complexity buildings, §6.1.1).
Rows are extended past a corridor end that joins another corridor so the corner
of the building is filled; whatever an earlier row or corridor already covers is
subtracted later (room_partition.py), so the extension never overlaps.
"""
from dataclasses import dataclass
from typing import List, Sequence, Tuple

Rect = Tuple[float, float, float, float]  # x0, y0, x1, y1

SHAPES = ("straight", "L", "T", "loop")


@dataclass
class CorridorSpec:
    rect: Rect
    axis: str   # "x" or "y": the direction the corridor runs
    group: int  # corridor rectangles of one group become one ground-truth corridor


@dataclass
class RowSpec:
    rect: Rect
    axis: str    # rooms are cut across this axis (the axis of the corridor they face)
    row: int     # 0 = front row (doors onto the corridor), 1 = behind the front row
    corridor: int


@dataclass
class Skeleton:
    corridors: List[CorridorSpec]
    rows: List[RowSpec]
    inner_block: Rect = None  # loop only: the space enclosed by the corridor ring


def _side_rows(corr: Rect, axis: str, side: int, depths: Sequence[float], corridor: int,
               extend_start: bool, extend_end: bool) -> List[RowSpec]:
    """Rows of rooms on one side (+1 = towards +y or +x) of a corridor rectangle."""
    x0, y0, x1, y1 = corr
    rows, offset = [], 0.0
    for k, d in enumerate(depths):
        far = offset + d
        es, ee = (far if extend_start else 0.0), (far if extend_end else 0.0)
        if axis == "x":
            ya, yb = (y1 + offset, y1 + far) if side > 0 else (y0 - far, y0 - offset)
            rect = (x0 - es, ya, x1 + ee, yb)
        else:
            xa, xb = (x1 + offset, x1 + far) if side > 0 else (x0 - far, x0 - offset)
            rect = (xa, y0 - es, xb, y1 + ee)
        rows.append(RowSpec(rect, axis, k, corridor))
        offset = far
    return rows


def straight(length: float, width: float, depths: Tuple[Sequence[float], Sequence[float]]) -> Skeleton:
    """One corridor along x with rows on both sides (depths[0] below, depths[1] above)."""
    corr = (0.0, 0.0, length, width)
    rows = _side_rows(corr, "x", -1, depths[0], 0, False, False) + \
        _side_rows(corr, "x", +1, depths[1], 0, False, False)
    return Skeleton([CorridorSpec(corr, "x", 0)], rows)


def l_shape(length: float, width: float, depths: Tuple[Sequence[float], Sequence[float]],
            split: float = 0.6) -> Skeleton:
    """Corridor along x, then turning up along y at its right end; one corridor group."""
    l1, l2 = length * split, length * (1.0 - split)
    a = (0.0, 0.0, l1, width)
    b = (l1 - width, width, l1, width + l2)
    # Only the outer side of the turn is extended into the corner; the inner rows stop at
    # the other corridor, so the outline has no step when the two sides differ in depth.
    rows = _side_rows(a, "x", -1, depths[0], 0, False, True) + \
        _side_rows(a, "x", +1, depths[1], 0, False, False) + \
        _side_rows(b, "y", +1, depths[0], 1, True, False) + \
        _side_rows(b, "y", -1, depths[1], 1, False, False)
    return Skeleton([CorridorSpec(a, "x", 0), CorridorSpec(b, "y", 0)], rows)


def t_shape(length: float, width: float, depths: Tuple[Sequence[float], Sequence[float]],
            split: float = 0.6) -> Skeleton:
    """Corridor along x with a branch up along y from its middle; two corridor groups."""
    l1, l2 = length * split, length * (1.0 - split)
    xm = round(l1 / 2.0 / 0.05) * 0.05
    a = (0.0, 0.0, l1, width)
    b = (xm, width, xm + width, width + l2)
    rows = _side_rows(a, "x", -1, depths[0], 0, False, False) + \
        _side_rows(b, "y", -1, depths[1], 1, False, False) + \
        _side_rows(b, "y", +1, depths[1], 1, False, False) + \
        _side_rows(a, "x", +1, depths[1], 0, False, False)
    return Skeleton([CorridorSpec(a, "x", 0), CorridorSpec(b, "y", 1)], rows)


def loop(length: float, width: float, depths: Tuple[Sequence[float], Sequence[float]],
         aspect: float = 1.5) -> Skeleton:
    """A rectangular corridor ring of perimeter ``length``: outer rows all round, inner rows
    facing the ring (depths[1], clipped to half the inner block); two L-shaped corridor groups."""
    h = length / (2.0 * (1.0 + aspect))
    w = aspect * h
    w, h = round(w / 0.05) * 0.05, round(h / 0.05) * 0.05
    bottom, top = (0.0, 0.0, w, width), (0.0, h - width, w, h)
    left, right = (0.0, width, width, h - width), (w - width, width, w, h - width)
    corridors = [CorridorSpec(bottom, "x", 0), CorridorSpec(left, "y", 0),
                 CorridorSpec(top, "x", 1), CorridorSpec(right, "y", 1)]
    rows = _side_rows(bottom, "x", -1, depths[0], 0, True, True) + \
        _side_rows(top, "x", +1, depths[0], 2, True, True) + \
        _side_rows(left, "y", -1, depths[0], 1, True, True) + \
        _side_rows(right, "y", +1, depths[0], 3, True, True)
    inner = (width, width, w - width, h - width)
    half_h, half_w = (inner[3] - inner[1]) / 2.0, (inner[2] - inner[0]) / 2.0

    def clip(ds, limit):
        out, acc = [], 0.0
        for d in ds:
            if acc + d > limit:
                if limit - acc >= 3.0:
                    out.append(round((limit - acc) / 0.05) * 0.05)
                break
            out.append(d)
            acc += d
        return out
    rows += _side_rows(bottom, "x", +1, clip(depths[1], half_h), 0, False, False) + \
        _side_rows(top, "x", -1, clip(depths[1], half_h), 2, False, False) + \
        _side_rows(left, "y", +1, clip(depths[1], half_w), 1, False, False) + \
        _side_rows(right, "y", -1, clip(depths[1], half_w), 3, False, False)
    return Skeleton(corridors, rows, inner)


def build(shape: str, length: float, width: float,
          depths: Tuple[Sequence[float], Sequence[float]]) -> Skeleton:
    if shape == "straight":
        return straight(length, width, depths)
    if shape == "L":
        return l_shape(length, width, depths)
    if shape == "T":
        return t_shape(length, width, depths)
    if shape == "loop":
        return loop(length, width, depths)
    raise ValueError("unknown corridor shape %r (choose from %s)" % (shape, ", ".join(SHAPES)))
