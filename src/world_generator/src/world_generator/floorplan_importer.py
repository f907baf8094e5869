"""Importer of a floor-plan image with a ground-truth room segmentation image (doc/interfaces.md), in the
conventions of the IPA room-segmentation test maps (ipa320/ipa_coverage_planning):

- the plan is read as grey; an alpha channel is composited over the ROS unknown grey 205, so
  transparent pixels are outside, never free;
- free = grey >= 250 (IPA's own rule). The ten real plans hold 255 (254 in a scan) for free
  space, 178 / 180 or 205 for the outside, 204 / 211 / 170 for wall fill and inaccessible
  blocks, and anti-aliased edges between; map_server's free_thresh (grey > 205) would make the
  light-grey wall fill free, so it is not used here;
- the outside becomes solid: free components touching the image border are the outside of a
  plan drawn on white; of the rest only the largest 4-connected component (the building) stays
  free, so specks and sealed pockets cannot count in the explored-% denominator (doc/interfaces.md, Measurements);
- ground-truth rooms: 4-connected components of the GT's white (grey > 250) pixels, restricted
  to the building; a segment covering less than 1 m² there is dropped; ids 1..K in raster order
  of the components' first pixel;
- start pose: in the largest GT room (ties: lowest id) in which the robot fits, the pixel
  farthest from every pixel outside that room (walls and the GT's door lines) by a Euclidean
  distance transform, among the pixels whose wall clearance exceeds the robot radius; first in
  raster order on ties; yaw 0. Without GT rooms the building itself is the room.

World frame: map_server's for the source image (origin at its bottom-left corner, y up); the
world is then cropped to 0.3 m of wall around the building (Stage fits the bitmap to its box).
"""
import hashlib
import math
import os
from typing import List, Optional, Tuple

import numpy as np
from scipy import ndimage

from .free_space import FOUR
from .imported_world import FREE, WALL, crop_to_walls, pixel_to_world, rooms_from_labels
from .map_yaml_importer import MapImportError, classify, load_gray
from .world_bundle import WorldData

FREE_MIN_GREY = 250         # IPA: < 250 occupied, >= 250 free
GT_WHITE_MIN_GREY = 251     # IPA's GT rooms: white means > 250
ALPHA_BACKGROUND = 205      # ROS unknown grey: what a transparent pixel shows
MIN_ROOM_M2 = 1.0
ROBOT_RADIUS = 0.2          # the robot of doc/interfaces.md / stage_world_writer
START_RULE = ("largest GT room where the robot fits; its pixel farthest from the room's outside "
              "(distance transform) with wall clearance > robot radius; yaw 0")


class FloorplanError(ValueError):
    """Input that cannot become a world: unreadable image, sizes differ, no free space, ..."""


def read_gray(path: str, what: str) -> np.ndarray:
    try:
        return load_gray(path, alpha_over=ALPHA_BACKGROUND)
    except MapImportError as e:
        # map_formats names the file "image PATH: problem"; say which of the two inputs it is.
        message = str(e)
        raise FloorplanError(what + " " + message if message.startswith("image ") else message)


def free_pixels(gray: np.ndarray) -> np.ndarray:
    """Free = grey >= FREE_MIN_GREY, through map_server's trinary classifier (unknown = wall)."""
    # p = (255 - v) / 255 < free_thresh  <=>  v > 255 - 255 * free_thresh = FREE_MIN_GREY - 0.5
    free_thresh = (255.0 - FREE_MIN_GREY + 0.5) / 255.0
    return classify(gray, 0, free_thresh, free_thresh, "wall") == FREE


def building_mask(free: np.ndarray) -> Tuple[np.ndarray, List[str]]:
    """The building's free space: the largest 4-connected free component not touching the border."""
    notes = []
    lab, n = ndimage.label(free, structure=FOUR)
    sizes = np.bincount(lab.ravel(), minlength=n + 1)
    border = set(np.unique(np.concatenate([lab[0], lab[-1], lab[:, 0], lab[:, -1]])).tolist()) - {0}
    inner = [k for k in range(1, n + 1) if k not in border]
    if border and inner:
        notes.append("%d free component(s) touching the image border taken as the outside (%d px)"
                     % (len(border), int(sum(sizes[k] for k in border))))
    if not inner:
        # Nothing is enclosed: an open map, or an outer wall with a gap onto a white outside.
        inner = list(range(1, n + 1))
        notes.append("the free space reaches the image border: no outside could be told apart "
                     "(is the outer wall closed?); the world gets a wall frame")
    keep = max(inner, key=lambda k: (sizes[k], -k))     # ties: first in raster order
    others = int(sum(sizes[k] for k in inner) - sizes[keep])
    if others:
        notes.append("%d free pixel(s) in %d component(s) apart from the building's largest free component "
                     "made solid" % (others, len(inner) - 1))
    return lab == keep, notes


def gt_labels(gt_gray: np.ndarray, inside: np.ndarray, resolution: float):
    """Room labels (uint16, 0 = none) from the GT's white segments; returns labels, total, dropped."""
    lab, n = ndimage.label(gt_gray >= GT_WHITE_MIN_GREY, structure=FOUR)
    lab[~inside] = 0
    sizes = np.bincount(lab.ravel(), minlength=n + 1)
    min_px = MIN_ROOM_M2 / resolution ** 2
    kept = [k for k in range(1, n + 1) if sizes[k] >= min_px - 1e-9]
    remap = np.zeros(n + 1, np.uint16)
    if len(kept) > np.iinfo(np.uint16).max:
        raise FloorplanError("the ground truth has %d segments, more than a 16-bit label image holds" % len(kept))
    remap[kept] = np.arange(1, len(kept) + 1)
    return remap[lab], n, n - len(kept)


def choose_start(inside: np.ndarray, labels: np.ndarray, origin, resolution: float,
                 robot_radius: float = ROBOT_RADIUS):
    """Start pose (x, y, 0), the room id it is in (0: none) and its wall clearance [m]."""
    clearance = ndimage.distance_transform_edt(inside) * resolution
    fits = clearance > robot_radius
    ids = np.bincount(labels.ravel().astype(np.int64))
    order = sorted((k for k in range(1, ids.size) if ids[k]), key=lambda k: (-ids[k], k))
    for k in order or [0]:
        mask = labels == k if k else inside
        ok = mask & fits
        if not ok.any():
            continue
        depth = ndimage.distance_transform_edt(mask)
        depth[~ok] = -1.0
        row, col = np.unravel_index(int(np.argmax(depth)), depth.shape)
        x, y = pixel_to_world(inside.shape, origin, resolution, row, col)
        return (x, y, 0.0), k, float(clearance[row, col])
    raise FloorplanError("no free pixel has more than %.2f m wall clearance: the robot fits nowhere" % robot_radius)


def sha256(path: str) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def import_floorplan(map_path: str, gt_path: str, resolution: float,
                     name: Optional[str] = None) -> Tuple[WorldData, List[str]]:
    """A world from a floor-plan image and its GT segmentation; returns it and notes for the user."""
    if not (isinstance(resolution, (int, float)) and math.isfinite(resolution) and resolution > 0):
        raise FloorplanError("--resolution must be a number > 0 [m/px], got %r" % (resolution,))
    name = name or os.path.splitext(os.path.basename(map_path))[0]
    gray = read_gray(map_path, "map")
    gt = read_gray(gt_path, "ground-truth")
    if gt.shape != gray.shape:
        raise FloorplanError("ground truth %s is %dx%d px, the map %s %dx%d px" % (
            gt_path, gt.shape[1], gt.shape[0], map_path, gray.shape[1], gray.shape[0]))
    free = free_pixels(gray)
    if not free.any():
        raise FloorplanError("%s has no free pixel (grey >= %d)" % (map_path, FREE_MIN_GREY))
    inside, notes = building_mask(free)
    labels, n_segments, n_dropped = gt_labels(gt, inside, resolution)
    bitmap = np.where(inside, FREE, WALL).astype(np.uint8)
    h, w = gray.shape
    try:
        bitmap, labels, origin, crop_notes = crop_to_walls(bitmap, labels, (0.0, 0.0), resolution)
    except ValueError as e:
        raise FloorplanError("%s: %s" % (map_path, e))
    notes += crop_notes
    pose, start_room, clearance = choose_start(bitmap == FREE, labels, origin, resolution)
    rooms = rooms_from_labels(labels, origin, resolution)
    if not rooms:
        notes.append("the ground truth has no white segment of %.0f m2 or more in the building" % MIN_ROOM_M2)
    meta = {
        "generator": "import_floorplan", "source": os.path.abspath(map_path),
        "ground_truth_source": os.path.abspath(gt_path),
        "source_sha256": sha256(map_path), "ground_truth_sha256": sha256(gt_path),
        "source_size_px": [w, h],
        "extent_m": [round(bitmap.shape[1] * resolution, 3), round(bitmap.shape[0] * resolution, 3)],
        "segmentation": "gt_white_flood_fill",
        "classification": {"free_min_grey": FREE_MIN_GREY, "gt_white_min_grey": GT_WHITE_MIN_GREY,
                           "alpha_background_grey": ALPHA_BACKGROUND, "min_room_m2": MIN_ROOM_M2},
        "outside_free_px": int(free.sum() - inside.sum()),
        "gt_segments": int(n_segments), "gt_segments_dropped": int(n_dropped),
        "start_rule": START_RULE, "start_room": int(start_room), "start_clearance_m": round(clearance, 3),
    }
    return WorldData(name, bitmap, labels, origin, resolution, pose, rooms, meta), notes
