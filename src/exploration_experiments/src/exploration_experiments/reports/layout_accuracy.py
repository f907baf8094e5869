"""How right map_analyzer's rooms are: each room of a rooms.geojson (thesis §4.3, map frame) against the world's
ground-truth rooms (`<world>_rooms.json`, world frame) moved into the map frame (map_analyzer's
doc/measurements/2026-12-18-layout-accuracy.md).

Frames: the SLAM map frame starts at the robot's start pose (REP 105; SPEC §2), so a world point p_w is
p_m = R(-yaw) (p_w - start) in the map frame, the transform the navigator's explored % and map alignment use
(partial_map doc/navigator.md).

A room's ground-truth match is the true room its polygon overlaps most (area of the intersection); a room
overlapping none is unmatched. Scores of a matched room, with P the predicted polygon and G its match:
IoU = |P ∩ G| / |P ∪ G|, area ratio = |P| / |G|, over-prediction = the share of P in other true rooms
(`over_other_share`) and outside every true room (`over_outside_share`), under-prediction = the share of G
outside P (`under_share`). With the snapshot's occupancy grid, also the unknown m² of the snapshot inside G
(`gt_unknown_m2`, what the room really had left to see, against the room's `real_area`, the gain the layout
gives its frontier, §4.3.5) and the known share of G (`gt_known_share`).

Pure functions on shapely geometry and numpy arrays; no ROS.
"""
import json
import math
import os
from dataclasses import dataclass

import numpy as np
import shapely
from shapely import affinity
from shapely.geometry import Polygon, shape

UNKNOWN = -1


@dataclass
class TrueRoom:
    id: int
    kind: str              # room / corridor / hall
    polygon: object        # shapely Polygon, map frame
    area_m2: float


@dataclass
class LayoutRoom:
    id: int
    partial: bool
    predicted: bool
    frontier_id: int
    real_area: float       # unknown m² inside the polygon (§4.3.5, unknown-pixel method)
    external_area: float   # m² of the polygon outside the explored contour (§4.3.5, contour method)
    polygon: object        # shapely Polygon, map frame


class LayoutAccuracyError(Exception):
    """Bad input: a missing or malformed file; the message is one line."""


def world_to_map(geometry, start):
    """A world-frame shapely geometry in the map frame of a run that started at start = (x, y, yaw)."""
    x, y, yaw = start
    moved = affinity.translate(geometry, -x, -y)
    return affinity.rotate(moved, -yaw, origin=(0.0, 0.0), use_radians=True)


def map_to_world(geometry, start):
    x, y, yaw = start
    turned = affinity.rotate(geometry, yaw, origin=(0.0, 0.0), use_radians=True)
    return affinity.translate(turned, x, y)


def _valid(polygon):
    if polygon.is_valid:
        return polygon
    fixed = shapely.make_valid(polygon)
    parts = [g for g in getattr(fixed, "geoms", [fixed]) if g.geom_type in ("Polygon", "MultiPolygon")]
    return shapely.union_all(parts) if parts else Polygon()


def true_rooms_from_document(doc, start):
    """TrueRoom list of a parsed `<world>_rooms.json` (world metres), moved into the map frame."""
    rooms = []
    for entry in doc.get("rooms", []):
        ring = entry.get("polygon") or []
        if len(ring) < 3:
            continue
        poly = _valid(world_to_map(Polygon(ring), start))
        if poly.is_empty:
            continue
        rooms.append(TrueRoom(int(entry["id"]), str(entry.get("kind", "room")), poly, float(poly.area)))
    return rooms


def load_true_rooms(rooms_json, start):
    """TrueRoom list of a `<world>_rooms.json` in the map frame; LayoutAccuracyError on bad input."""
    if not os.path.isfile(rooms_json):
        raise LayoutAccuracyError("no ground-truth rooms file %s" % rooms_json)
    try:
        with open(rooms_json) as handle:
            doc = json.load(handle)
        rooms = true_rooms_from_document(doc, start)
    except (OSError, ValueError, KeyError, TypeError) as error:
        raise LayoutAccuracyError("%s: %s" % (rooms_json, error))
    if not rooms:
        raise LayoutAccuracyError("%s holds no room polygon" % rooms_json)
    return rooms


def layout_rooms_from_document(doc):
    """LayoutRoom list of a parsed rooms.geojson (map_analyzer's geojson_export)."""
    if doc.get("type") != "FeatureCollection":
        raise ValueError("not a GeoJSON FeatureCollection")
    rooms = []
    for feature in doc.get("features", []):
        props = feature.get("properties") or {}
        poly = _valid(shape(feature["geometry"]))
        rooms.append(LayoutRoom(int(props.get("id", len(rooms))), bool(props.get("partial", False)),
                                bool(props.get("predicted", False)), int(props.get("frontier_id", -1)),
                                float(props.get("real_area", 0.0)), float(props.get("external_area", 0.0)), poly))
    return rooms


def load_layout_rooms(geojson_path):
    """LayoutRoom list of a rooms.geojson; LayoutAccuracyError on a missing or malformed file."""
    try:
        with open(geojson_path) as handle:
            doc = json.load(handle)
        return layout_rooms_from_document(doc)
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as error:
        raise LayoutAccuracyError("%s: %s" % (geojson_path, error))


def best_match(polygon, true_rooms):
    """(TrueRoom, overlap m²) of the true room overlapping `polygon` most; (None, 0.0) when none does."""
    best, best_overlap = None, 0.0
    if polygon.is_empty:
        return None, 0.0
    for room in true_rooms:
        if not room.polygon.intersects(polygon):
            continue
        overlap = room.polygon.intersection(polygon).area
        if overlap > best_overlap:
            best, best_overlap = room, overlap
    return best, best_overlap


def overlap_shares(polygon, match, true_rooms):
    """(share of polygon in true rooms other than match, share outside every true room)."""
    area = polygon.area
    if area <= 0:
        return 0.0, 0.0
    inside_any = shapely.union_all([r.polygon for r in true_rooms if r.polygon.intersects(polygon)])
    in_rooms = polygon.intersection(inside_any).area if not inside_any.is_empty else 0.0
    in_match = polygon.intersection(match.polygon).area if match is not None else 0.0
    return max(0.0, in_rooms - in_match) / area, max(0.0, area - in_rooms) / area


@dataclass
class OccupancyGrid:
    """A snapshot's occupancy (100 / 0 / -1, row 0 at the bottom) with its map-frame origin."""
    data: np.ndarray
    resolution: float
    origin: tuple          # map (x, y) of the bottom-left corner of cell (0, 0); the snapshots have yaw 0


def polygon_cells(polygon, grid):
    """(rows, cols) of the grid cells whose centre lies in polygon."""
    if polygon.is_empty:
        return np.zeros(0, int), np.zeros(0, int)
    x0, y0, x1, y1 = polygon.bounds
    res, (ox, oy) = grid.resolution, grid.origin
    h, w = grid.data.shape
    c0, c1 = max(0, int(math.floor((x0 - ox) / res))), min(w - 1, int(math.ceil((x1 - ox) / res)))
    r0, r1 = max(0, int(math.floor((y0 - oy) / res))), min(h - 1, int(math.ceil((y1 - oy) / res)))
    if c1 < c0 or r1 < r0:
        return np.zeros(0, int), np.zeros(0, int)
    rr, cc = np.mgrid[r0:r1 + 1, c0:c1 + 1]
    inside = shapely.contains_xy(polygon, ox + (cc + 0.5) * res, oy + (rr + 0.5) * res)
    return rr[inside], cc[inside]


def unknown_and_known_share(polygon, grid):
    """(unknown m² of the grid inside polygon, known share of polygon's cells); cells off the grid are
    unknown (the SLAM map has not grown there yet)."""
    rows, cols = polygon_cells(polygon, grid)
    total_cells = polygon.area / (grid.resolution ** 2)
    if total_cells <= 0:
        return 0.0, 0.0
    known = int(np.count_nonzero(grid.data[rows, cols] != UNKNOWN))
    unknown_cells = max(0.0, total_cells - known)
    return unknown_cells * grid.resolution ** 2, min(1.0, known / total_cells)


SCORE_COLUMNS = ["room_id", "partial", "predicted", "frontier_id", "area_m2", "real_area_m2", "external_area_m2",
                 "gt_id", "gt_kind", "gt_area_m2", "overlap_m2", "iou", "area_ratio", "over_other_share",
                 "over_outside_share", "under_share", "gt_unknown_m2", "gt_known_share", "gt_matches"]


def score_room(room, true_rooms, grid=None):
    """One dict (SCORE_COLUMNS) for a LayoutRoom; the ground-truth columns are None when unmatched."""
    area = room.polygon.area
    row = {"room_id": room.id, "partial": int(room.partial), "predicted": int(room.predicted),
           "frontier_id": room.frontier_id, "area_m2": area, "real_area_m2": room.real_area,
           "external_area_m2": room.external_area}
    match, overlap = best_match(room.polygon, true_rooms)
    for key in SCORE_COLUMNS[7:]:
        row[key] = None
    if match is None:
        return row
    union = area + match.area_m2 - overlap
    other, outside = overlap_shares(room.polygon, match, true_rooms)
    row.update({"gt_id": match.id, "gt_kind": match.kind, "gt_area_m2": match.area_m2, "overlap_m2": overlap,
                "iou": overlap / union if union > 0 else 0.0,
                "area_ratio": area / match.area_m2 if match.area_m2 > 0 else math.inf,
                "over_other_share": other, "over_outside_share": outside,
                "under_share": max(0.0, 1.0 - overlap / match.area_m2) if match.area_m2 > 0 else 0.0})
    if grid is not None:
        row["gt_unknown_m2"], row["gt_known_share"] = unknown_and_known_share(match.polygon, grid)
    return row


def score_layout(layout_rooms, true_rooms, grid=None):
    """score_room for every room of one layout, in the layout's order; `gt_matches` counts the rooms of the
    layout with the same match (more than 1: the layout splits that true room)."""
    rows = [score_room(room, true_rooms, grid) for room in layout_rooms]
    counts = {}
    for row in rows:
        if row["gt_id"] is not None:
            counts[row["gt_id"]] = counts.get(row["gt_id"], 0) + 1
    for row in rows:
        row["gt_matches"] = counts.get(row["gt_id"]) if row["gt_id"] is not None else None
    return rows
