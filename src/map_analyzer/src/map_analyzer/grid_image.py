"""Step 1 (thesis §4.3.1): occupancy grid -> grey image m.

White (255) free, grey (127) unknown, black (0) occupied, on the grid's own pixel grid
(row 0 = bottom row of the map).
"""
import cv2
import numpy as np

FREE, UNKNOWN, OCCUPIED = 255, 127, 0


def grid_to_image(data, occupied_threshold=65):
    data = np.asarray(data)
    img = np.full(data.shape, FREE, dtype=np.uint8)
    img[data < 0] = UNKNOWN
    img[data >= occupied_threshold] = OCCUPIED
    return img


def remove_speckle(img, max_cells):
    """Turn occupied blobs of at most `max_cells` cells (8-connected) into free cells.

    gmapping-style maps carry isolated occupied cells (laser noise, chair legs); Hough would
    otherwise turn their Canny edges into short spurious segments.
    """
    if max_cells < 1:
        return img
    occ = (img == OCCUPIED).astype(np.uint8)
    n, labels, stats, _ = cv2.connectedComponentsWithStats(occ, connectivity=8)
    small = np.flatnonzero(stats[:, cv2.CC_STAT_AREA] <= max_cells)
    small = small[small > 0]
    if small.size == 0:
        return img
    out = img.copy()
    out[np.isin(labels, small)] = FREE
    return out


class GridWindow:
    """A window of a larger grid that reads like the whole grid: `shape` is the grid's, and
    `win[rows, cols]` (integer arrays, grid cells inside the grid) gives the window's values,
    `fill` outside it (the pipeline analyses the known part's window of a SLAM map,
    pipeline._crop_window). The steps compute in grid-frame coordinates, bit for bit as on the
    whole grid, and only their cell look-ups go through the window."""

    def __init__(self, arr, origin, shape, fill):
        self.arr = arr
        self.r0, self.c0 = origin
        self.shape = tuple(shape)
        self.fill = fill
        self.dtype = arr.dtype

    def __getitem__(self, index):
        rows, cols = index
        rr = np.asarray(rows) - self.r0
        cc = np.asarray(cols) - self.c0
        h, w = self.arr.shape
        inside = (rr >= 0) & (rr < h) & (cc >= 0) & (cc < w)
        out = np.full(rr.shape, self.fill, dtype=self.arr.dtype)
        out[inside] = self.arr[rr[inside], cc[inside]]
        return out

    def block(self, r0, r1, c0, c1):
        """Cells [r0, r1) x [c0, c1) of the grid (a copy, `fill` outside the window)."""
        out = np.full((r1 - r0, c1 - c0), self.fill, dtype=self.arr.dtype)
        h, w = self.arr.shape
        a0, a1 = max(r0, self.r0), min(r1, self.r0 + h)
        b0, b1 = max(c0, self.c0), min(c1, self.c0 + w)
        if a0 < a1 and b0 < b1:
            out[a0 - r0:a1 - r0, b0 - c0:b1 - c0] = self.arr[a0 - self.r0:a1 - self.r0, b0 - self.c0:b1 - self.c0]
        return out


def as_grid(arr, window, fill):
    """`arr` (a window at `window` = ((row, col), grid shape), or None for the whole grid) as
    the grid reads it."""
    if window is None or (tuple(window[0]) == (0, 0) and tuple(window[1]) == arr.shape):
        return arr
    return GridWindow(arr, window[0], window[1], fill)


def block(arr, r0, r1, c0, c1):
    return arr.block(r0, r1, c0, c1) if isinstance(arr, GridWindow) else arr[r0:r1, c0:c1]
