"""Importer of a map_server map (YAML + image) into a world.

Pixels are classified as map_server does (trinary mode): with ``negate`` 0 the occupancy
of a pixel is p = (255 - v) / 255; p > occupied_thresh is a wall, p < free_thresh is
free, anything between is unknown and becomes a wall (or free with ``unknown="free"``).
The optional label image (16-bit, same size) gives the ground-truth rooms.
"""
import json
import os
from typing import Optional, Tuple

import cv2
import numpy as np
from map_formats import MapFormatError, map_server
from map_formats.images import average_grey, read_image

from .imported_world import FREE, WALL, auto_start_pose, crop_to_walls, rooms_from_labels
from .world_bundle import WorldData


class MapImportError(ValueError):
    """A malformed map_server YAML or an unreadable image."""


def read_map_yaml(path: str) -> dict:
    """The YAML's fields (map_formats.map_server's reader); a rotated origin cannot be a Stage bitmap."""
    try:
        meta = map_server.read_yaml(path)
    except MapFormatError as e:
        raise MapImportError(str(e))
    if abs(meta.origin[2]) > 1e-9:
        raise MapImportError("%s: a rotated map origin (yaw %.3f) is not supported by Stage bitmaps" % (path, meta.origin[2]))
    return {"image": meta.image, "resolution": meta.resolution, "origin": meta.origin[:2], "negate": meta.negate,
            "occupied_thresh": meta.occupied_thresh, "free_thresh": meta.free_thresh, "mode": meta.mode}


def read_kinds(path: str) -> dict:
    """Room kinds by id from a ground-truth JSON (``{"rooms": [{"id": k, "kind": ...}]}``)."""
    try:
        with open(path) as f:
            doc = json.load(f)
        return {int(r["id"]): str(r["kind"]) for r in doc["rooms"]}
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise MapImportError("cannot read room kinds from %s: %s" % (path, e))


def classify(gray: np.ndarray, negate: int, occupied_thresh: float, free_thresh: float, unknown: str) -> np.ndarray:
    """map_server's trinary classification, to a 0 (wall) / 255 (free) bitmap; unknown becomes `unknown`."""
    occ = map_server.occupancy(gray, negate, occupied_thresh, free_thresh)
    free = occ == map_server.FREE if unknown == "wall" else occ != map_server.OCCUPIED
    return np.where(free, FREE, WALL).astype(np.uint8)


def load_gray(path: str, alpha_over: Optional[float] = None) -> np.ndarray:
    """8-bit grey of an image file (map_formats' decoding): colour channels averaged, 16 bits to 8.

    Alpha is ignored, as map_server does, unless ``alpha_over`` is given: then the grey is
    composited over that background value (a floor plan's transparent outside).
    """
    try:
        return np.round(average_grey(read_image(path), alpha_over)).astype(np.uint8)
    except MapFormatError as e:
        raise MapImportError(str(e))


def import_map(yaml_path: str, name: str, start: Optional[Tuple[float, float, float]] = None,
               labels_path: Optional[str] = None, unknown: str = "wall",
               rooms_path: Optional[str] = None) -> Tuple[WorldData, list]:
    """A world from a map_server map; returns it and a list of notes for the user."""
    if unknown not in ("wall", "free"):
        raise MapImportError("unknown must be 'wall' or 'free', got %r" % unknown)
    meta = read_map_yaml(yaml_path)
    gray = load_gray(meta["image"])
    if gray.size == 0 or min(gray.shape) < 3:
        raise MapImportError("map image %s is empty or too small" % meta["image"])
    bitmap = classify(gray, meta["negate"], meta["occupied_thresh"], meta["free_thresh"], unknown)
    if labels_path:
        labels = cv2.imread(labels_path, cv2.IMREAD_UNCHANGED)
        if labels is None or labels.shape[:2] != bitmap.shape:
            raise MapImportError("label image %s is unreadable or not %dx%d" % (labels_path, bitmap.shape[1], bitmap.shape[0]))
        labels = labels.astype(np.uint16)
    else:
        labels = np.zeros(bitmap.shape, np.uint16)
    labels[bitmap == WALL] = 0
    try:
        bitmap, labels, origin, notes = crop_to_walls(bitmap, labels, meta["origin"], meta["resolution"])
        pose = start or auto_start_pose(bitmap, origin, meta["resolution"])
    except ValueError as e:
        raise MapImportError("%s: %s" % (yaml_path, e))
    kinds = read_kinds(rooms_path) if rooms_path else None
    rooms = rooms_from_labels(labels, origin, meta["resolution"], kinds)
    if not labels_path:
        notes.append("no --labels image: the ground truth has no rooms")
    extra = {"generator": "import_map", "source": os.path.abspath(yaml_path),
             "segmentation": "labels" if labels_path else "none"}
    return WorldData(name, bitmap, labels, origin, meta["resolution"], pose, rooms, extra), notes
