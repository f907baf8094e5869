"""Step 2b (thesis §4.3.1): contour of the explored part of the map as a polygon.

As in the thesis, unknown becomes white and known (free or occupied) black, and the outer
contours are extracted (Suzuki's border following, cv2.findContours). Holes are filled: an
unknown pocket enclosed by known cells is inside the contour, which is what makes it drop out
of the external area (§4.4).
"""
import cv2
import numpy as np
import shapely
from shapely.geometry import Polygon

from .grid_image import UNKNOWN


def explored_contour(img, resolution, min_area=1.0, origin=(0, 0)):
    """Return (filled mask uint8 {0,1}, list of shapely Polygons in grid metres, largest first).

    Components of known cells smaller than `min_area` [m^2] (stray laser hits) are ignored.
    `origin`: (row, col) of `img` in the grid when it is a window of it (the mask is the
    window's, the polygons in the grid frame).
    """
    known = (img != UNKNOWN).astype(np.uint8)
    contours, _ = cv2.findContours(known, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    min_px = min_area / (resolution * resolution)
    keep = [c for c in contours if cv2.contourArea(c) >= min_px or len(contours) == 1]
    mask = np.zeros_like(known)
    if keep:
        cv2.drawContours(mask, keep, -1, 1, thickness=cv2.FILLED)
    polys = []
    for c in keep:
        pts = (c.reshape(-1, 2) + np.array([origin[1], origin[0]])).astype(float)
        if len(pts) < 3:
            continue
        poly = Polygon((pts + 0.5) * resolution)
        # Contour points are cell centres; grow by half a cell so the polygon covers the cells.
        poly = shapely.make_valid(poly).buffer(0.5 * resolution, join_style="mitre")
        if not poly.is_empty:
            polys.append(poly)
    polys.sort(key=lambda p: -p.area)
    return mask, polys
