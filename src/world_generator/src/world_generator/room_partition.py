"""Cutting rows of the skeleton into rooms (thesis §6.1.1: offices and classrooms along corridors).

Every row rectangle, minus what corridors and earlier rows already cover, is cut
across its corridor's axis at random room widths. With ``oblique_prob`` > 0 some
cuts are slanted, which makes oblique walls shared by two trapezoidal rooms.
Pieces too small or too narrow to be rooms are merged into a neighbour.
"""
import math
from typing import List, Sequence

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon, box
from shapely.ops import unary_union

GRID = 0.05  # every generated coordinate is snapped to the bitmap's pixel grid


def snap(value: float) -> float:
    return round(value / GRID) * GRID


def clean(geom):
    """Snap to the pixel grid so neighbouring rooms share exactly the same edges."""
    return shapely.set_precision(geom, GRID / 5.0)


def polygons_of(geom) -> List[Polygon]:
    if geom.is_empty:
        return []
    if isinstance(geom, Polygon):
        return [geom]
    if isinstance(geom, MultiPolygon):
        return list(geom.geoms)
    return [g for g in getattr(geom, "geoms", []) if isinstance(g, Polygon)]


def cut_positions(lo: float, hi: float, wmin: float, wmax: float, rng: np.random.Generator) -> List[float]:
    """Cut coordinates from lo to hi with spacings in [wmin, wmax] (when hi - lo >= wmin)."""
    cuts, pos = [lo], lo
    while hi - pos > wmax:
        w = snap(rng.uniform(wmin, wmax))
        if hi - (pos + w) < wmin:
            # Too little would be left for a last room: split what remains in two.
            w = snap((hi - pos) / 2.0)
        pos += w
        cuts.append(pos)
    cuts.append(hi)
    return cuts


def cut_piece(piece: Polygon, axis: str, wmin: float, wmax: float, rng: np.random.Generator,
              oblique_prob: float = 0.0, max_angle_deg: float = 30.0) -> List[Polygon]:
    """Cut one row piece into rooms across ``axis``; slanted cuts give oblique walls."""
    x0, y0, x1, y1 = piece.bounds
    lo, hi, across = (x0, x1, y1 - y0) if axis == "x" else (y0, y1, x1 - x0)
    cuts = cut_positions(lo, hi, wmin, wmax, rng)
    # Slant of each cut (offset of its far end along the axis); the ends never slant.
    slants = [0.0] * len(cuts)
    for i in range(1, len(cuts) - 1):
        if oblique_prob > 0 and rng.random() < oblique_prob:
            room_gap = min(cuts[i] - cuts[i - 1], cuts[i + 1] - cuts[i])
            s = across * math.tan(math.radians(rng.uniform(12.0, max_angle_deg)))
            s = min(s, room_gap - 2.0 - abs(slants[i - 1]))
            if s > 0.5:
                slants[i] = snap(s) * (1 if rng.random() < 0.5 else -1)
    rooms = []
    for i in range(len(cuts) - 1):
        a, b, sa, sb = cuts[i], cuts[i + 1], slants[i], slants[i + 1]
        if axis == "x":
            cell = Polygon([(a, y0), (b, y0), (b + sb, y1), (a + sa, y1)])
        else:
            cell = Polygon([(x0, a), (x0, b), (x1, b + sb), (x1, a + sa)])
        rooms += polygons_of(clean(piece.intersection(cell)))
    return rooms


def too_small(poly: Polygon, min_area: float, min_width: float) -> bool:
    return poly.area < min_area or poly.buffer(-min_width / 2.0, join_style="mitre").is_empty


def shared_length(a: Polygon, b: Polygon) -> float:
    inter = a.boundary.intersection(b.boundary)
    return inter.length if not inter.is_empty else 0.0


def merge_small(rooms: List[Polygon], min_area: float, min_width: float) -> List[Polygon]:
    """Merge every too-small piece into the neighbour it shares the longest boundary with."""
    rooms = list(rooms)
    changed = True
    while changed:
        changed = False
        for i, r in enumerate(rooms):
            if not too_small(r, min_area, min_width):
                continue
            best, best_len = None, 0.0
            for j, other in enumerate(rooms):
                if j != i:
                    length = shared_length(r, other)
                    if length > best_len:
                        best, best_len = j, length
            if best is None or best_len < 0.5:
                continue
            merged = clean(unary_union([r, rooms[best]]))
            if not isinstance(merged, Polygon):
                continue
            rooms[best] = merged.simplify(GRID / 10.0)
            del rooms[i]
            changed = True
            break
    return rooms


def fill_rows(rows: Sequence, claimed, wmin: float, wmax: float, rng: np.random.Generator,
              oblique_prob: float = 0.0, back_widths: float = 1.25):
    """Cut every skeleton row into rooms. Returns [(polygon, row_index)] and the claimed union.

    Back rows (row >= 1) use wider rooms so their walls do not line up with the front row's.
    """
    out = []
    for spec in rows:
        rect = box(*spec.rect)
        piece_geom = clean(rect.difference(claimed))
        claimed = clean(unary_union([claimed, rect]))
        scale = back_widths if spec.row >= 1 else 1.0
        for piece in polygons_of(piece_geom):
            if piece.area < 1.0:
                continue
            for room in cut_piece(piece, spec.axis, wmin * scale, wmax * scale, rng, oblique_prob):
                out.append((room, spec.row))
    return out, claimed
