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
