"""Step 2a (thesis §4.3.1): wall line segments S by Canny edge detection + probabilistic Hough.

Canny runs on the image of the walls only (occupied black, free and unknown white). The thesis
runs it on the grey image m, where the free/unknown border (a frontier, not a wall) also yields
edges and then segments; restricting it to walls keeps frontiers from creating false walls.
"""
import math

import cv2
import numpy as np

from .grid_image import OCCUPIED


def detect_wall_segments(img, resolution, params):
    """Return segments as an (N, 4) array [x1, y1, x2, y2] in grid-frame metres."""
    occ = (img == OCCUPIED).astype(np.uint8)
    # Closing bridges the one-cell gaps of broken or dotted walls (gmapping maps, walls
    # rasterized at an angle) so that Hough sees them as continuous lines.
    k = 2 * int(round(params.wall_closing / resolution)) + 1
    if k > 1:
        occ = cv2.morphologyEx(occ, cv2.MORPH_CLOSE, np.ones((k, k), np.uint8))
    walls = np.where(occ > 0, 0, 255).astype(np.uint8)
    # A one-pixel white border so walls touching the image border still get both edges.
    walls = cv2.copyMakeBorder(walls, 1, 1, 1, 1, cv2.BORDER_CONSTANT, value=255)
    # A slight blur turns the staircase of a wall rasterized at an angle into a straight
    # ramp, so Canny's edges (and Hough's segments) follow the wall, not its pixel steps.
    if params.canny_blur_sigma > 0:
        walls = cv2.GaussianBlur(walls, (0, 0), params.canny_blur_sigma / resolution)
    edges = cv2.Canny(walls, params.canny_low, params.canny_high, apertureSize=3)
    rho = max(1.0, params.hough_rho / resolution)
    theta = math.radians(params.hough_theta_deg)
    votes = max(2, int(round(params.hough_vote_length / resolution)))
    min_len = max(2.0, params.hough_min_line_length / resolution)
    gap = max(0.0, params.hough_max_line_gap / resolution)
    lines = cv2.HoughLinesP(edges, rho, theta, votes, minLineLength=min_len, maxLineGap=gap)
    if lines is None:
        return np.zeros((0, 4))
    seg = lines.reshape(-1, 4).astype(float) - 1.0  # undo the border
    seg = seg[segment_support(seg, occ) >= params.segment_min_support]
    # Pixel (col, row) centre -> grid-frame metres.
    return (seg + 0.5) * resolution


def segment_support(seg_px, occ):
    """Fraction of each segment (pixel coords) lying within one cell of a wall cell.

    Probabilistic Hough may chain edge pixels of different walls into a slanted segment that
    crosses free space (e.g. through a doorway); such a segment has low support.
    """
    if len(seg_px) == 0:
        return np.zeros(0)
    near = cv2.dilate(occ, np.ones((3, 3), np.uint8)) > 0
    length = np.hypot(seg_px[:, 2] - seg_px[:, 0], seg_px[:, 3] - seg_px[:, 1])
    n = np.maximum(2, np.ceil(length).astype(int) + 1)
    out = np.empty(len(seg_px))
    h, w = occ.shape
    for i, (s, k) in enumerate(zip(seg_px, n)):
        t = np.linspace(0.0, 1.0, k)
        x = np.clip(np.round(s[0] + t * (s[2] - s[0])).astype(int), 0, w - 1)
        y = np.clip(np.round(s[1] + t * (s[3] - s[1])).astype(int), 0, h - 1)
        out[i] = near[y, x].mean()
    return out
