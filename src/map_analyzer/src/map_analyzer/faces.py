"""Step 5 (thesis §4.3.1): faces of the arrangement of representative lines, and their edges.

The representative lines are clipped to the working extent (bounding box of the known cells
plus a margin, inside the grid), noded together with the extent's border and polygonized with
shapely. Faces of a line arrangement in a box are convex polygons without holes.

Every face boundary is split into elementary edges (between consecutive nodes). An edge shared
by two faces is an adjacency; each edge knows the representative line it lies on (or -1 for the
extent border) and how much of it is covered by observed wall segments of that line.
"""
from dataclasses import dataclass

import cv2
import numpy as np
import shapely
from shapely.geometry import box


@dataclass
class Arrangement:
    polygons: list           # shapely Polygons, grid metres
    areas: np.ndarray        # (F,) m^2
    labels: np.ndarray       # (H, W) int32 face id per cell, -1 outside the extent
    edge_a: np.ndarray       # (E, 2) first endpoint
    edge_b: np.ndarray       # (E, 2) second endpoint
    edge_length: np.ndarray  # (E,)
    edge_line: np.ndarray    # (E,) index of the WallLine, -1 on the extent border
    edge_covered: np.ndarray # (E,) length covered by observed walls
    edge_faces: np.ndarray   # (E, 2) faces on both sides, -1 if none
    face_edges: list         # per face, array of edge ids
    extent: tuple            # (xmin, ymin, xmax, ymax)

    @property
    def n_faces(self):
        return len(self.polygons)

    def coverage(self):
        """Fraction of each edge covered by walls (the weight w(o, o') of §4.3.1)."""
        return np.where(self.edge_length > 0, self.edge_covered / np.maximum(self.edge_length, 1e-12), 0.0)

    def neighbours(self):
        """List of (face, face, edge) triples for interior edges."""
        inner = np.flatnonzero((self.edge_faces[:, 0] >= 0) & (self.edge_faces[:, 1] >= 0))
        return self.edge_faces[inner, 0], self.edge_faces[inner, 1], inner


def translate_arrangement(arr, window, shape, resolution):
    """The arrangement of a window at (row, col) `window` of a grid of `shape` cells, with its
    label raster placed in the grid (pipeline._crop_window; everything else is in the grid's
    frame already)."""
    r0, c0 = window
    if (r0, c0) == (0, 0) and arr.labels.shape == tuple(shape):
        return arr
    labels = np.full(shape, -1, dtype=np.int32)
    h, w = arr.labels.shape
    labels[r0:r0 + h, c0:c0 + w] = arr.labels
    return Arrangement(arr.polygons, arr.areas, labels, arr.edge_a, arr.edge_b, arr.edge_length, arr.edge_line,
                       arr.edge_covered, arr.edge_faces, arr.face_edges, arr.extent)


def working_extent(img_known, resolution, margin, window=None):
    """Bounding box of the known cells grown by `margin`, inside the grid [grid metres];
    `window` = ((row, col), grid shape) when `img_known` is a window of the grid."""
    rows, cols = np.nonzero(img_known)
    h, w = img_known.shape
    if window is not None:
        (r0, c0), (h, w) = window
        rows, cols = rows + r0, cols + c0
    if rows.size == 0:
        return (0.0, 0.0, w * resolution, h * resolution)
    xmin = max(0.0, cols.min() * resolution - margin)
    ymin = max(0.0, rows.min() * resolution - margin)
    xmax = min(w * resolution, (cols.max() + 1) * resolution + margin)
    ymax = min(h * resolution, (rows.max() + 1) * resolution + margin)
    return (xmin, ymin, xmax, ymax)


def build_arrangement(lines, extent, shape, resolution, origin=(0, 0)):
    """Faces of the lines in `extent` [grid metres]; the label raster has `shape` and starts at
    cell `origin` (row, col) of the grid (a window of it, pipeline._crop_window)."""
    xmin, ymin, xmax, ymax = extent
    frame = box(xmin, ymin, xmax, ymax)
    diag = np.hypot(xmax - xmin, ymax - ymin) + 1.0
    cx, cy = 0.5 * (xmin + xmax), 0.5 * (ymin + ymax)
    geoms = [frame.exterior]
    for ln in lines:
        n, u = ln.normal, ln.direction
        # Point of the line closest to the extent centre, then +-diag along it.
        c = np.array([cx, cy])
        p = c + (ln.offset - c @ n) * n
        seg = shapely.clip_by_rect(shapely.linestrings([p - diag * u, p + diag * u]), xmin, ymin, xmax, ymax)
        if not seg.is_empty and seg.length > 1e-9:
            geoms.append(seg)
    noded = shapely.union_all(geoms)
    parts = shapely.get_parts(noded)
    faces = [f for f in shapely.get_parts(shapely.polygonize(parts)) if f.area > 1e-10]
    return _edges_and_raster(faces, lines, extent, shape, resolution, origin)


def _edges_and_raster(faces, lines, extent, shape, resolution, origin=(0, 0)):
    # Elementary edges of all face rings at once: consecutive ring vertices, keyed by their
    # endpoints rounded to a micrometre (noding makes shared vertices bit-identical anyway).
    rings = shapely.get_exterior_ring(np.asarray(faces, dtype=object))
    xy, owner = shapely.get_coordinates(rings, return_index=True)
    same = owner[1:] == owner[:-1]
    a, b, fo = xy[:-1][same], xy[1:][same], owner[:-1][same]
    ka = np.round(a * 1e6).astype(np.int64)
    kb = np.round(b * 1e6).astype(np.int64)
    keep = (ka != kb).any(axis=1)
    a, b, fo, ka, kb = a[keep], b[keep], fo[keep], ka[keep], kb[keep]
    swap = (ka[:, 0] > kb[:, 0]) | ((ka[:, 0] == kb[:, 0]) & (ka[:, 1] > kb[:, 1]))
    lo = np.where(swap[:, None], kb, ka)
    hi = np.where(swap[:, None], ka, kb)
    _, first, inv = np.unique(np.hstack([lo, hi]), axis=0, return_index=True, return_inverse=True)
    inv = inv.ravel()
    n_edges = first.size
    edge_a, edge_b = a[first], b[first]
    edge_faces = np.full((n_edges, 2), -1, dtype=int)
    order = np.argsort(inv, kind="stable")
    e_sorted, f_sorted = inv[order], fo[order]
    head = np.ones(e_sorted.size, dtype=bool)
    head[1:] = e_sorted[1:] != e_sorted[:-1]
    edge_faces[e_sorted[head], 0] = f_sorted[head]
    edge_faces[e_sorted[~head], 1] = f_sorted[~head]
    bounds = np.searchsorted(fo, np.arange(len(faces) + 1))  # fo is sorted by face
    face_edges = [inv[bounds[f]:bounds[f + 1]] for f in range(len(faces))]
    ea = edge_a
    length = np.hypot(*(edge_b - edge_a).T) if len(ea) else np.zeros(0)
    edge_line = np.full(len(ea), -1, dtype=int)
    covered = np.zeros(len(ea))
    if lines and len(ea):
        mid = 0.5 * (edge_a + edge_b)
        normals = np.array([ln.normal for ln in lines])           # (L, 2)
        offsets = np.array([ln.offset for ln in lines])
        dist = np.abs(mid @ normals.T - offsets[None, :])           # (E, L)
        d = (edge_b - edge_a) / np.maximum(length, 1e-12)[:, None]
        along = np.abs(d @ normals.T)                                # ~0 when parallel
        dist = np.where(along < 1e-4, dist, np.inf)
        best = np.argmin(dist, axis=1)
        ok = dist[np.arange(len(ea)), best] < 1e-4
        edge_line[ok] = best[ok]
        for li in np.unique(edge_line[ok]):
            sel = np.flatnonzero(edge_line == li)
            u = lines[li].direction
            covered[sel] = lines[li].covered_length(edge_a[sel] @ u, edge_b[sel] @ u)
        covered = np.minimum(covered, length)
    labels = np.full(shape, -1, dtype=np.int32)
    # Rings from the vectorized coordinates (no per-face shapely calls); 4 fractional bits.
    pts_all = np.round(xy * (16.0 / resolution) - 8.0).astype(np.int32)  # -0.5 px: pixel centres
    if tuple(origin) != (0, 0):  # into the window: a whole number of pixels, exact
        pts_all -= np.array([16 * origin[1], 16 * origin[0]], dtype=np.int32)
    ring_bounds = np.searchsorted(owner, np.arange(len(faces) + 1))
    for fi in range(len(faces)):
        cv2.fillPoly(labels, [pts_all[ring_bounds[fi]:ring_bounds[fi + 1] - 1]], int(fi), lineType=cv2.LINE_8, shift=4)
    areas = shapely.area(np.asarray(faces, dtype=object))
    return Arrangement(faces, areas, labels, edge_a, edge_b, length, edge_line, covered,
                       edge_faces, face_edges, extent)


def classify_faces(arr, contour_mask, threshold, resolution, origin=(0, 0)):
    """Internal faces: more than `threshold` of the face inside the contour (§4.3.1).

    The overlap is measured on cells (face raster against the filled contour mask), which is
    exact up to a cell and costs one bincount for all faces. Faces smaller than a cell use the
    contour cell under their centroid.
    """
    f = arr.n_faces
    lab = arr.labels.ravel()
    valid = lab >= 0
    total = np.bincount(lab[valid], minlength=f).astype(float)
    inside = np.bincount(lab[valid], weights=contour_mask.ravel()[valid].astype(float), minlength=f)
    frac = np.where(total > 0, inside / np.maximum(total, 1), 0.0)
    tiny = np.flatnonzero(total == 0)
    if tiny.size:
        c = shapely.centroid(np.asarray(arr.polygons, dtype=object)[tiny])
        xy = shapely.get_coordinates(c)
        r = np.clip((xy[:, 1] / resolution).astype(int) - origin[0], 0, contour_mask.shape[0] - 1)
        q = np.clip((xy[:, 0] / resolution).astype(int) - origin[1], 0, contour_mask.shape[1] - 1)
        frac[tiny] = contour_mask[r, q]
    return frac > threshold, frac
