"""layout.png: the layout drawn over the map (like thesis Figures 4.10-4.16).

Grey map; each room filled with its own colour; partial rooms outlined in thick orange;
the predicted extension of a room (polygon minus observed polygon) cross-hatched; wall
segments green, representative lines thin red, the contour blue, frontier cells magenta.
The image is flipped so that +y is up, as in rviz.
"""
import colorsys

import cv2
import numpy as np
import shapely

from .grid_image import grid_to_image


def room_colour(k):
    r, g, b = colorsys.hsv_to_rgb((k * 0.618034) % 1.0, 0.55, 0.95)
    return int(b * 255), int(g * 255), int(r * 255)  # BGR


def _px(pts, res, scale):
    return np.round(np.asarray(pts) / res * scale * 16.0 - 8.0 * scale).astype(np.int32)


def _poly_px(geom, res, scale):
    out = []
    for g in getattr(geom, "geoms", [geom]):
        if g.is_empty or g.geom_type != "Polygon":
            continue
        out.append(_px(np.asarray(g.exterior.coords), res, scale))
    return out


def render_overlay(grid, result, scale=None):
    res = grid.resolution
    if scale is None:
        scale = max(1, int(np.ceil(800 / max(grid.width, grid.height))))
        scale = min(scale, 6)
    base = grid_to_image(grid.data)
    img = cv2.cvtColor(cv2.resize(base, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST), cv2.COLOR_GRAY2BGR)
    fill = img.copy()
    for k, r in enumerate(result.rooms):
        cv2.fillPoly(fill, _poly_px(r.polygon, res, scale), room_colour(k), shift=4)
    img = cv2.addWeighted(fill, 0.45, img, 0.55, 0)
    hatch = np.zeros(img.shape[:2], dtype=np.uint8)
    step = 6 * scale
    for c in range(-img.shape[0], img.shape[1], step):
        cv2.line(hatch, (c, 0), (c + img.shape[0], img.shape[0]), 255, max(1, scale // 2))
    for k, r in enumerate(result.rooms):
        if r.predicted:
            ext = shapely.difference(r.polygon, r.observed_polygon)
            m = np.zeros_like(hatch)
            cv2.fillPoly(m, _poly_px(ext, res, scale), 255, shift=4)
            img[(m > 0) & (hatch > 0)] = room_colour(k)
            cv2.polylines(img, _poly_px(ext, res, scale), True, (60, 60, 60), 1, cv2.LINE_AA, shift=4)
    for ln in result.lines or []:
        p = ln.offset * ln.normal
        d = 1e4 * ln.direction
        cv2.line(img, tuple(_px(p - d, res, scale)), tuple(_px(p + d, res, scale)), (90, 90, 230), 1, cv2.LINE_AA, shift=4)
    if result.segments is not None:
        for s in result.segments:
            cv2.line(img, tuple(_px(s[:2], res, scale)), tuple(_px(s[2:], res, scale)), (40, 170, 40), max(1, scale // 2), cv2.LINE_AA, shift=4)
    for k, r in enumerate(result.rooms):
        colour = (0, 140, 255) if r.partial else (50, 50, 50)
        cv2.polylines(img, _poly_px(r.polygon, res, scale), True, colour, 2 if r.partial else 1, cv2.LINE_AA, shift=4)
    if result.contour is not None:
        cv2.polylines(img, _poly_px(result.contour, res, scale), True, (220, 120, 0), 1, cv2.LINE_AA, shift=4)
    for rows, cols in result.frontier_cells:
        for rr, cc in zip(rows, cols):
            cv2.rectangle(img, (int(cc * scale), int(rr * scale)), (int(cc * scale + scale - 1), int(rr * scale + scale - 1)), (200, 0, 200), -1)
    return np.ascontiguousarray(img[::-1])
