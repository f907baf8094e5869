"""Step 2a (thesis §4.3.1): wall line segments S by Canny edge detection + probabilistic Hough.

Canny runs on the image of the walls only (occupied black, free and unknown white). The thesis
runs it on the grey image m, where the free/unknown border (a frontier, not a wall) also yields
edges and then segments; restricting it to walls keeps frontiers from creating false walls.
"""
import math

import cv2
import numpy as np

from .grid_image import OCCUPIED, GridWindow, as_grid, block


def wall_image(img, resolution, params):
    """Wall cells (uint8 0/1) after a closing that bridges the one-cell gaps of broken or
    dotted walls (gmapping maps, walls rasterized at an angle, walls drawn as two outlines)."""
    occ = (img == OCCUPIED).astype(np.uint8)
    k = 2 * int(round(params.wall_closing / resolution)) + 1
    if k > 1:
        occ = cv2.morphologyEx(occ, cv2.MORPH_CLOSE, np.ones((k, k), np.uint8))
    return occ


def clutter_mask(walls, unknown, resolution, max_length):
    """Wall components (8-connected, after the closing) no longer than `max_length` that are
    fully seen (no unknown cell next to them): furniture, columns, stray blobs (§4.3.1 wants
    walls; a building's walls are connected and long). A short piece next to unknown cells
    may be the seen part of a longer wall and is kept."""
    out = np.zeros(walls.shape, dtype=bool)
    if max_length <= 0:
        return out
    n, lab, stats, _ = cv2.connectedComponentsWithStats(walls, connectivity=8)
    if n <= 1:
        return out
    w, h = stats[1:, cv2.CC_STAT_WIDTH], stats[1:, cv2.CC_STAT_HEIGHT]
    cand = np.flatnonzero(np.minimum(w, h) * resolution <= max_length) + 1
    if cand.size == 0:
        return out
    near_unknown = cv2.dilate(unknown.astype(np.uint8), np.ones((5, 5), np.uint8)) > 0
    touch = np.bincount(lab[near_unknown], minlength=n) > 0
    small = np.zeros(n, dtype=bool)
    for k in cand:
        if touch[k]:
            continue
        x, y, bw, bh = stats[k, :4]
        ys, xs = np.nonzero(lab[y:y + bh, x:x + bw] == k)
        (_, _), (a, b), _ = cv2.minAreaRect(np.column_stack([xs, ys]).astype(np.float32))
        small[k] = (max(a, b) + 1) * resolution <= max_length
    return small[lab]


def segments_on(seg_m, mask, resolution, window=None):
    """Fraction of each segment (grid metres) within one cell of `mask` (a window of the grid
    at `window`, see detect_wall_segments)."""
    return segment_support(seg_m / resolution - 0.5, mask.astype(np.uint8), window)


def detect_wall_segments(img, resolution, params, occ=None, frame=None):
    """Return segments as an (N, 4) array [x1, y1, x2, y2] in grid-frame metres.

    `frame` = ((row, col), (rows, cols)): `img` is the window at (row, col) of a grid of that
    size (pipeline._crop_window). The image filters run on the window (beyond it all is
    unknown, and the window's margin is wider than the filters); Hough runs on the edges placed
    in the whole grid's frame (its accumulator bins rho = x cos + y sin of the pixel
    coordinates, which shifted coordinates would round into other bins), and the support test
    and the refit work in grid pixel coordinates: the segments are the whole grid's, bit for bit."""
    # Hough sees the closed walls, so broken walls give continuous lines.
    occ = wall_image(img, resolution, params) if occ is None else occ
    walls = np.where(occ > 0, 0, 255).astype(np.uint8)
    # A one-pixel white border so walls touching the image border still get both edges.
    walls = cv2.copyMakeBorder(walls, 1, 1, 1, 1, cv2.BORDER_CONSTANT, value=255)
    # A slight blur turns the staircase of a wall rasterized at an angle into a straight
    # ramp, so Canny's edges (and Hough's segments) follow the wall, not its pixel steps.
    if params.canny_blur_sigma_px > 0:
        walls = cv2.GaussianBlur(walls, (0, 0), params.canny_blur_sigma_px)
    edges = cv2.Canny(walls, params.canny_low, params.canny_high, apertureSize=3)
    rho = max(1.0, params.hough_rho / resolution)
    theta = math.radians(params.hough_theta_deg)
    votes = max(2, int(round(params.hough_vote_length / resolution)))
    min_len = max(2.0, params.hough_min_line_length / resolution)
    gap = max(0.0, params.hough_max_line_gap / resolution)
    # HoughLinesP removes the pixels of every segment it returns, also of segments the support
    # test then rejects, and the wall under them is lost. A second pass on the edge pixels that
    # no accepted segment explains recovers those walls.
    found = []
    (r0, c0), shape = ((0, 0), img.shape) if frame is None else frame
    if (r0, c0) == (0, 0) and tuple(shape) == img.shape:
        remaining = edges.copy()
    else:
        remaining = np.zeros((shape[0] + 2, shape[1] + 2), np.uint8)
        remaining[r0:r0 + edges.shape[0], c0:c0 + edges.shape[1]] = edges
    for _ in range(2):
        lines = cv2.HoughLinesP(remaining, rho, theta, votes, minLineLength=min_len, maxLineGap=gap)
        if lines is None:
            break
        seg = lines.reshape(-1, 4).astype(float) - 1.0  # undo the border
        seg = seg[segment_support(seg, occ, frame) >= params.segment_min_support]
        if len(seg) == 0:
            break
        found.append(seg)
        for x1, y1, x2, y2 in np.round(seg + 1.0).astype(int):
            cv2.line(remaining, (x1, y1), (x2, y2), 0, 5)
    if not found:
        return np.zeros((0, 4))
    seg = np.vstack(found)
    seg = refine_segments(seg, as_grid(edges[1:-1, 1:-1], frame, 0))
    # Pixel (col, row) centre -> grid-frame metres.
    return (seg + 0.5) * resolution


def segment_support(seg_px, occ, window=None):
    """Fraction of each segment (grid pixel coords) lying within one cell of a wall cell
    (`occ`: the window at `window` of the grid, or the whole grid).

    Probabilistic Hough may chain edge pixels of different walls into a slanted segment that
    crosses free space (e.g. through a doorway); such a segment has low support.
    """
    if len(seg_px) == 0:
        return np.zeros(0)
    near = as_grid(cv2.dilate(occ, np.ones((3, 3), np.uint8)) > 0, window, False)
    length = np.hypot(seg_px[:, 2] - seg_px[:, 0], seg_px[:, 3] - seg_px[:, 1])
    n = np.maximum(2, np.ceil(length).astype(int) + 1)       # one sample per pixel
    idx = np.repeat(np.arange(len(seg_px)), n)
    start = np.repeat(np.cumsum(n) - n, n)
    t = (np.arange(idx.size) - start) / (n[idx] - 1.0)
    h, w = near.shape
    x = np.clip(np.round(seg_px[idx, 0] + t * (seg_px[idx, 2] - seg_px[idx, 0])).astype(int), 0, w - 1)
    y = np.clip(np.round(seg_px[idx, 1] + t * (seg_px[idx, 3] - seg_px[idx, 1])).astype(int), 0, h - 1)
    return np.bincount(idx, near[y, x], minlength=len(seg_px)) / n


def refine_segments(seg_px, edges, band=3, max_turn_deg=1.5):
    """Least-squares refit of every segment to the Canny edge pixels within `band` pixels of it.

    HoughLinesP may start a segment on one face of a wall and end it on the other (the two
    Canny edges of a wall are 2-3 pixels apart), which tilts a 15 deg wall by ~0.7 deg, i.e.
    20 cm over 16 m. An orthogonal regression (cv2.fitLine) over the edge pixels
    of both faces within `band` pixels removes that tilt. Endpoints are projected onto the
    refitted line. A refit turning the segment by more than `max_turn_deg` is rejected: near a
    junction the band also holds the edges of the crossing wall.
    """
    cos_max = np.cos(np.radians(max_turn_deg))
    out = seg_px.copy()
    h, w = edges.shape
    edge_mask = (edges > 0).astype(np.uint8) if not isinstance(edges, GridWindow) else \
        GridWindow((edges.arr > 0).astype(np.uint8), (edges.r0, edges.c0), edges.shape, 0)
    # The loop runs over Python floats and OpenCV calls (findNonZero gives the edge pixels in
    # the row-major order np.nonzero did, so fitLine sums the same float32 points in the same
    # order): the same refit with less NumPy overhead per segment (profiled on the laser tours, doc/measurements/2026-12-18-layout-latency.md).
    for i, (x1, y1, x2, y2) in enumerate(seg_px.tolist()):
        c0 = int(max(0, min(x1, x2) - band - 1)); c1 = int(min(w, max(x1, x2) + band + 2))
        r0 = int(max(0, min(y1, y2) - band - 1)); r1 = int(min(h, max(y1, y2) + band + 2))
        roi = np.zeros((r1 - r0, c1 - c0), np.uint8)
        cv2.line(roi, (int(round(x1)) - c0, int(round(y1)) - r0), (int(round(x2)) - c0, int(round(y2)) - r0),
                 1, 2 * band + 1)
        nz = cv2.findNonZero(cv2.bitwise_and(roi, block(edge_mask, r0, r1, c0, c1)))
        if nz is None or len(nz) < 3:
            continue
        vx, vy, px, py = cv2.fitLine((nz.reshape(-1, 2) + np.array([c0, r0], np.int32)).astype(np.float32),
                                     cv2.DIST_L2, 0, 0.01, 0.01).ravel()
        d = np.array([vx, vy])
        p0 = np.array([px, py])
        s_dir = np.array([x2 - x1, y2 - y1])
        if abs(d @ s_dir) < cos_max * np.linalg.norm(s_dir):
            continue
        for k, e in ((0, np.array([x1, y1])), (2, np.array([x2, y2]))):
            out[i, k:k + 2] = p0 + d * float((e - p0) @ d)
    return out
