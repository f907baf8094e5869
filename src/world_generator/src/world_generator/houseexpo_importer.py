"""Importer of a HouseExpo floor plan (Li et al. 2019, github.com/TeaganLi/HouseExpo).

HouseExpo's public description of its JSON files:
- ``id`` (string): house id; ``room_num`` (int): number of rooms;
- ``bbox``: {"min": [x1, y1], "max": [x2, y2]}, the house's bounding box in metres;
- ``verts``: [[x, y], ...] in metres, one closed contour whose inside is the free space of the
  whole house (rooms joined by their door openings; walls are everything outside it);
- ``room_category``: {category: [[x1, y1, x2, y2], ...]}, an axis-aligned bounding box per room
  of each SUNCG category (e.g. "kitchen", "bedroom", "hallway", "living_room").
HouseExpo's own renderer draws y as the image row (a mirror image); we keep its metric
coordinates with y up, as REP 103 has it. A room is its bounding box intersected with the
free space; where boxes overlap the smaller room wins. Free space outside every box keeps
label 0. Hallways become corridors; halls and lobbies halls.
"""
import json
import math
from typing import Optional, Tuple

import numpy as np
from shapely.geometry import MultiPolygon, Polygon, box
from shapely.ops import unary_union
from shapely.validation import make_valid

from .imported_world import FREE, WALL, auto_start_pose, crop_to_walls
from .rasterization import fill_polygon
from .world_bundle import WorldData

CORRIDOR_CATEGORIES = {"hallway", "corridor", "entryway", "hall_way"}
HALL_CATEGORIES = {"hall", "lobby"}


class HouseExpoError(ValueError):
    """A file that does not follow the HouseExpo JSON format."""


def kind_of(category: str) -> str:
    c = category.lower()
    if c in CORRIDOR_CATEGORIES:
        return "corridor"
    if c in HALL_CATEGORIES:
        return "hall"
    return "room"


def read_houseexpo(path: str) -> dict:
    try:
        with open(path) as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        raise HouseExpoError("cannot read HouseExpo JSON %s: %s" % (path, e))
    if not isinstance(doc, dict) or "verts" not in doc:
        raise HouseExpoError("%s: not a HouseExpo floor plan (no 'verts')" % path)
    try:
        verts = [(float(x), float(y)) for x, y in doc["verts"]]
    except (TypeError, ValueError):
        raise HouseExpoError("%s: 'verts' must be a list of [x, y] pairs in metres" % path)
    if len(verts) < 3 or not all(math.isfinite(v) for p in verts for v in p):
        raise HouseExpoError("%s: 'verts' needs at least three finite vertices" % path)
    rooms = []
    cats = doc.get("room_category", {}) or {}
    if not isinstance(cats, dict):
        raise HouseExpoError("%s: 'room_category' must map categories to bounding boxes" % path)
    for cat, boxes in cats.items():
        for b in boxes or []:
            try:
                x1, y1, x2, y2 = (float(v) for v in b)
            except (TypeError, ValueError):
                raise HouseExpoError("%s: room box %r of %r is not [x1, y1, x2, y2]" % (path, b, cat))
            rooms.append((cat, (min(x1, x2), min(y1, y2), max(x1, x2), max(y1, y2))))
    return {"id": str(doc.get("id", "")), "verts": verts, "rooms": rooms, "room_num": doc.get("room_num")}


def import_houseexpo(path: str, name: str, resolution: float = 0.05, pad: float = 0.3,
                     start: Optional[Tuple[float, float, float]] = None) -> Tuple[WorldData, list]:
    """A world from a HouseExpo JSON file; returns it and notes for the user."""
    house = read_houseexpo(path)
    # A self-touching or self-crossing contour is repaired; only its polygonal parts are free space.
    repaired = make_valid(Polygon(house["verts"]))
    free_poly = unary_union([g for g in getattr(repaired, "geoms", [repaired]) if isinstance(g, (Polygon, MultiPolygon))])
    if free_poly.is_empty or free_poly.area < 1.0:
        raise HouseExpoError("%s: the contour encloses less than 1 m^2" % path)
    x0, y0, x1, y1 = free_poly.bounds
    origin = (math.floor((x0 - pad) / resolution) * resolution, math.floor((y0 - pad) / resolution) * resolution)
    width = int(math.ceil((x1 + pad - origin[0]) / resolution))
    height = int(math.ceil((y1 + pad - origin[1]) / resolution))
    mask = np.zeros((height, width), np.uint8)
    fill_polygon(mask, free_poly, 1, origin, height, resolution)
    bitmap = np.where(mask > 0, FREE, WALL).astype(np.uint8)

    # Rooms: bigger boxes first so smaller (more specific) rooms overwrite the overlaps.
    labels = np.zeros((height, width), np.uint16)
    order = sorted(range(len(house["rooms"])), key=lambda i: -box(*house["rooms"][i][1]).area)
    entries = {}
    for k, i in enumerate(order, start=1):
        cat, b = house["rooms"][i]
        part = free_poly.intersection(box(*b))
        polys = [g for g in getattr(part, "geoms", [part]) if isinstance(g, Polygon) and not g.is_empty]
        if not polys:
            continue
        main = max(polys, key=lambda g: g.area)
        fill_polygon(labels, main, k, origin, height, resolution)
        entries[k] = (cat, main)
    labels[bitmap == WALL] = 0
    bitmap, labels, origin, notes = crop_to_walls(bitmap, labels, origin, resolution)
    rooms = []
    for k in sorted(entries):
        cat, poly = entries[k]
        pixels = int((labels == k).sum())
        if pixels == 0:
            notes.append("room %d (%s) is hidden by overlapping rooms" % (k, cat))
            continue
        ring = [[round(x, 3), round(y, 3)] for x, y in list(poly.exterior.coords)[:-1]]
        rooms.append({"id": k, "kind": kind_of(cat), "category": cat, "polygon": ring,
                      "area_m2": round(pixels * resolution ** 2, 2)})
    pose = start or auto_start_pose(bitmap, origin, resolution)
    extra = {"generator": "import_houseexpo", "source": path, "houseexpo_id": house["id"],
             "segmentation": "houseexpo bounding boxes"}
    if house["room_num"] is not None and house["room_num"] != len(house["rooms"]):
        notes.append("room_num says %s rooms, room_category lists %d" % (house["room_num"], len(house["rooms"])))
    return WorldData(name, bitmap, labels, origin, resolution, pose, rooms, extra), notes
