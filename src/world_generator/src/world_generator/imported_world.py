"""Shared steps of the importers: cropping to the walls (Stage's fit-to-bounding-box rule),
choosing a start pose, and room polygons from a label image."""
import math
from typing import List, Optional, Tuple

import cv2
import numpy as np
from scipy import ndimage

from .free_space import FOUR

WALL, FREE = 0, 255


def crop_to_walls(bitmap: np.ndarray, labels: np.ndarray, origin: Tuple[float, float], resolution: float,
                  keep_m: float = 0.3):
    """Crop (or frame) so wall pixels lie on all four borders; returns bitmap, labels, origin, notes.

    The crop keeps ``keep_m`` of wall around the free space's bounding box and drops the
    rest (e.g. the unknown outside of a SLAM map). Free pixels on the image border would
    let the robot drive off the map, so such a map gets a one-pixel wall frame.
    """
    notes = []
    free = bitmap == FREE
    if not free.any():
        raise ValueError("the map has no free pixel")
    m = max(1, int(math.ceil(keep_m / resolution - 1e-9)))
    rows, cols = np.flatnonzero(free.any(axis=1)), np.flatnonzero(free.any(axis=0))
    h, w = bitmap.shape
    r0, r1 = max(rows[0] - m, 0), min(rows[-1] + 1 + m, h)
    c0, c1 = max(cols[0] - m, 0), min(cols[-1] + 1 + m, w)
    bitmap, labels = bitmap[r0:r1, c0:c1].copy(), labels[r0:r1, c0:c1].copy()
    origin = (origin[0] + c0 * resolution, origin[1] + (h - r1) * resolution)
    border = np.concatenate([bitmap[0], bitmap[-1], bitmap[:, 0], bitmap[:, -1]])
    if (border != WALL).any():
        bitmap = np.pad(bitmap, 1, constant_values=WALL)
        labels = np.pad(labels, 1, constant_values=0)
        origin = (origin[0] - resolution, origin[1] - resolution)
        notes.append("free pixels touched the image border: added a one-pixel wall frame")
    return bitmap, labels, origin, notes


def pixel_to_world(shape, origin, resolution, row, col):
    return (origin[0] + (col + 0.5) * resolution, origin[1] + (shape[0] - row - 0.5) * resolution)


def auto_start_pose(bitmap: np.ndarray, origin, resolution: float) -> Tuple[float, float, float]:
    """The most open free pixel (largest wall clearance) of the largest free component, yaw 0."""
    free = bitmap == FREE
    lab, n = ndimage.label(free, structure=FOUR)
    if n == 0:
        raise ValueError("the map has no free pixel")
    sizes = ndimage.sum(free, lab, index=np.arange(1, n + 1))
    biggest = lab == (int(np.argmax(sizes)) + 1)
    clearance = ndimage.distance_transform_edt(free)
    clearance[~biggest] = 0
    row, col = np.unravel_index(int(np.argmax(clearance)), clearance.shape)
    x, y = pixel_to_world(bitmap.shape, origin, resolution, row, col)
    return (x, y, 0.0)


def rooms_from_labels(labels: np.ndarray, origin, resolution: float, kinds: Optional[dict] = None,
                      extra: Optional[dict] = None) -> List[dict]:
    """One entry per label value: the outline of its largest blob, in world metres."""
    rooms = []
    h = labels.shape[0]
    for k in sorted(int(v) for v in np.unique(labels) if v != 0):
        mask = (labels == k).astype(np.uint8)
        contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        if not contours:
            continue
        c = max(contours, key=cv2.contourArea)[:, 0, :]
        # Pixel corners rather than centres: the outline encloses the labelled pixels.
        poly = [[round(origin[0] + (u + 0.5) * resolution, 3), round(origin[1] + (h - v - 0.5) * resolution, 3)]
                for u, v in c]
        entry = {"id": k, "kind": (kinds or {}).get(k, "room"), "polygon": poly,
                 "area_m2": round(float(mask.sum()) * resolution ** 2, 2)}
        entry.update((extra or {}).get(k, {}))
        rooms.append(entry)
    return rooms


def parse_pose(text: str) -> Tuple[float, float, float]:
    try:
        vals = [float(v) for v in text.split(",")]
    except ValueError:
        vals = []
    if len(vals) not in (2, 3) or not all(math.isfinite(v) for v in vals):
        raise ValueError("a pose is X,Y[,YAW] in metres and radians, got %r" % text)
    return (vals[0], vals[1], vals[2] if len(vals) == 3 else 0.0)
