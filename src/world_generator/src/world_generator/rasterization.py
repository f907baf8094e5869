"""Rasterisation of a floor plan into the Stage bitmap and the room-label image.

Both images share one pixel grid: row 0 is the top (largest y), ``origin`` is the
world position of the bottom-left image corner. The image is cropped to the walls so
the outer wall touches all four borders (Stage scales a bitmap's occupied bounding
box to the floorplan size; with this crop that scaling is the identity).
"""
import math
from dataclasses import dataclass
from typing import Tuple

import numpy as np
from matplotlib.path import Path as MplPath

from .floor_plan import FloorPlan

FREE, WALL = 255, 0


@dataclass
class Raster:
    bitmap: np.ndarray   # uint8, 0 = wall, 255 = free
    labels: np.ndarray   # uint16, 0 = wall or outside, k = region id k
    origin: Tuple[float, float]
    resolution: float

    @property
    def size_m(self) -> Tuple[float, float]:
        h, w = self.bitmap.shape
        return w * self.resolution, h * self.resolution

    def world_to_pixel(self, x: float, y: float) -> Tuple[int, int]:
        """(row, col) of the pixel containing world point (x, y)."""
        col = int(math.floor((x - self.origin[0]) / self.resolution))
        row = self.bitmap.shape[0] - 1 - int(math.floor((y - self.origin[1]) / self.resolution))
        return row, col

    def pixel_to_world(self, row: int, col: int) -> Tuple[float, float]:
        """World coordinates of the centre of pixel (row, col)."""
        h = self.bitmap.shape[0]
        return (self.origin[0] + (col + 0.5) * self.resolution,
                self.origin[1] + (h - row - 0.5) * self.resolution)


def _ring_mask(coords, origin, height_px, resolution, shape):
    """Pixels whose centres lie inside the ring, within the ring's bounding box.

    Point-in-polygon on pixel centres (matplotlib's Path) is exact and symmetric; cv2.fillPoly
    would also fill the pixel past every right and bottom edge, thickening walls by a pixel.
    """
    pts = np.asarray(coords, dtype=float)[:, :2]
    u = (pts[:, 0] - origin[0]) / resolution            # pixel-edge coordinates (col)
    v = height_px - (pts[:, 1] - origin[1]) / resolution  # (row), row 0 at the top
    c0, c1 = max(int(np.floor(u.min())), 0), min(int(np.ceil(u.max())), shape[1])
    r0, r1 = max(int(np.floor(v.min())), 0), min(int(np.ceil(v.max())), shape[0])
    if c1 <= c0 or r1 <= r0:
        return None
    cc, rr = np.meshgrid(np.arange(c0, c1) + 0.5, np.arange(r0, r1) + 0.5)
    inside = MplPath(np.stack([u, v], axis=1)).contains_points(np.stack([cc.ravel(), rr.ravel()], axis=1))
    return (slice(r0, r1), slice(c0, c1)), inside.reshape(cc.shape)


def fill_polygon(img, polygon, value, origin, height_px, resolution):
    """Set the pixels of ``img`` whose centres are inside ``polygon`` (holes excluded) to ``value``."""
    if polygon.is_empty:
        return
    for poly in getattr(polygon, "geoms", [polygon]):
        ext = _ring_mask(poly.exterior.coords, origin, height_px, resolution, img.shape)
        if ext is None:
            continue
        window, mask = ext
        for hole in poly.interiors:
            h = _ring_mask(hole.coords, origin, height_px, resolution, img.shape)
            if h is None:
                continue
            (hr, hc), hmask = h
            sub = mask[hr.start - window[0].start:hr.stop - window[0].start,
                       hc.start - window[1].start:hc.stop - window[1].start]
            sub &= ~hmask
        img[window][mask] = value


def wall_polygons(plan: FloorPlan):
    return [w.segment.buffer(w.thickness / 2.0, cap_style="square", join_style="mitre") for w in plan.walls]


def door_polygons(plan: FloorPlan, resolution: float):
    """Door openings: width along the wall, through the whole wall thickness (plus a pixel)."""
    from shapely.geometry import Polygon
    out = []
    for d in plan.doors:
        (cx, cy), (ux, uy) = d.center, d.direction
        nx, ny = -uy, ux
        hw, ht = d.width / 2.0, d.wall_thickness / 2.0 + resolution
        out.append(Polygon([(cx - ux * hw - nx * ht, cy - uy * hw - ny * ht),
                            (cx + ux * hw - nx * ht, cy + uy * hw - ny * ht),
                            (cx + ux * hw + nx * ht, cy + uy * hw + ny * ht),
                            (cx - ux * hw + nx * ht, cy - uy * hw + ny * ht)]))
    return out


def rasterize(plan: FloorPlan, resolution: float = 0.05) -> Raster:
    walls = wall_polygons(plan)
    x0 = min(w.bounds[0] for w in walls)
    y0 = min(w.bounds[1] for w in walls)
    x1 = max(w.bounds[2] for w in walls)
    y1 = max(w.bounds[3] for w in walls)
    origin = (math.floor(x0 / resolution) * resolution, math.floor(y0 / resolution) * resolution)
    width = int(math.ceil((x1 - origin[0]) / resolution)) + 1
    height = int(math.ceil((y1 - origin[1]) / resolution)) + 1

    labels = np.zeros((height, width), np.uint16)
    for r in plan.regions:
        fill_polygon(labels, r.polygon, int(r.id), origin, height, resolution)
    wall_mask = np.zeros((height, width), np.uint8)
    for w in walls:
        fill_polygon(wall_mask, w, 1, origin, height, resolution)
    for d in door_polygons(plan, resolution):
        fill_polygon(wall_mask, d, 0, origin, height, resolution)
    bitmap = np.full((height, width), FREE, np.uint8)
    bitmap[wall_mask > 0] = WALL
    labels[wall_mask > 0] = 0

    # Crop to the walls' bounding box so the outer wall touches every border.
    rows = np.flatnonzero((bitmap == WALL).any(axis=1))
    cols = np.flatnonzero((bitmap == WALL).any(axis=0))
    r0, r1, c0, c1 = rows[0], rows[-1] + 1, cols[0], cols[-1] + 1
    bitmap, labels = bitmap[r0:r1, c0:c1].copy(), labels[r0:r1, c0:c1].copy()
    origin = (origin[0] + c0 * resolution, origin[1] + (height - r1) * resolution)
    return Raster(bitmap, labels, origin, resolution)
