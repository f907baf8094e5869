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
import yaml

from .imported_world import FREE, WALL, auto_start_pose, crop_to_walls, rooms_from_labels
from .world_bundle import WorldData


class MapImportError(ValueError):
    """A malformed map_server YAML or an unreadable image."""


def read_map_yaml(path: str) -> dict:
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise MapImportError("cannot read map YAML %s: %s" % (path, e))
    if not isinstance(doc, dict):
        raise MapImportError("%s is not a map_server YAML (expected a mapping)" % path)
    for key in ("image", "resolution", "origin"):
        if key not in doc:
            raise MapImportError("%s: missing key %r" % (path, key))
    try:
        res = float(doc["resolution"])
        origin = [float(v) for v in doc["origin"]]
    except (TypeError, ValueError):
        raise MapImportError("%s: resolution must be a number and origin [x, y, yaw]" % path)
    if res <= 0 or len(origin) < 2:
        raise MapImportError("%s: resolution must be > 0 and origin [x, y, yaw]" % path)
    if len(origin) > 2 and abs(origin[2]) > 1e-9:
        raise MapImportError("%s: a rotated map origin (yaw %.3f) is not supported by Stage bitmaps" % (path, origin[2]))
    image = doc["image"]
    if not os.path.isabs(image):
        image = os.path.join(os.path.dirname(os.path.abspath(path)), image)
    return {"image": image, "resolution": res, "origin": (origin[0], origin[1]),
            "negate": int(doc.get("negate", 0)), "occupied_thresh": float(doc.get("occupied_thresh", 0.65)),
            "free_thresh": float(doc.get("free_thresh", 0.196)), "mode": doc.get("mode", "trinary")}


def read_kinds(path: str) -> dict:
    """Room kinds by id from a ground-truth JSON (``{"rooms": [{"id": k, "kind": ...}]}``)."""
    try:
        with open(path) as f:
            doc = json.load(f)
        return {int(r["id"]): str(r["kind"]) for r in doc["rooms"]}
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise MapImportError("cannot read room kinds from %s: %s" % (path, e))


def classify(gray: np.ndarray, negate: int, occupied_thresh: float, free_thresh: float, unknown: str) -> np.ndarray:
    """map_server's trinary classification, to a 0 (wall) / 255 (free) bitmap."""
    v = gray.astype(np.float64)
    p = v / 255.0 if negate else (255.0 - v) / 255.0
    out = np.full(gray.shape, WALL if unknown == "wall" else FREE, np.uint8)
    out[p < free_thresh] = FREE
    out[p > occupied_thresh] = WALL
    return out


def load_gray(path: str, alpha_over: Optional[float] = None) -> np.ndarray:
    """8-bit grey of an image file: colour channels averaged, 16 bits scaled to 8.

    Alpha is ignored, as map_server does, unless ``alpha_over`` is given: then the grey is
    composited over that background value (a floor plan's transparent outside, SPEC §8).
    """
    # Checked first: OpenCV prints its own warning for a missing file, we want one line.
    if not os.path.isfile(path):
        raise MapImportError("cannot read map image %s: no such file" % path)
    img = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if img is None or img.size == 0:
        raise MapImportError("cannot read map image %s" % path)
    v = np.asarray(img, dtype=np.float64)
    if img.dtype == np.uint16:
        v = v / 257.0
    if v.ndim == 3:
        alpha = v[:, :, 3] / 255.0 if (alpha_over is not None and v.shape[2] == 4) else None
        # map_server averages the colour channels.
        v = v[:, :, :3].mean(axis=2)
        if alpha is not None:
            v = alpha * v + (1.0 - alpha) * float(alpha_over)
    return v.round().astype(np.uint8)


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
