"""Frontier detection for the offline tool (`layout --frontiers auto`), thesis §4.2.1.

Edge cells are free cells 4-adjacent to an unknown cell; frontiers are their connected
groups. 8-connectivity is used to group them (the exploration node's Frontier messages use
4-connected groups): on a map rotated by e.g. 37 deg a frontier is a staircase of cells
that touch only diagonally, and 4-connectivity would shatter it into single cells that
never reach the frontier threshold. No robot pose is known offline, so every group is kept.
"""
import cv2
import numpy as np


def edge_cells(free, unknown):
    unk = np.pad(unknown, 1, constant_values=False)
    near = unk[:-2, 1:-1] | unk[2:, 1:-1] | unk[1:-1, :-2] | unk[1:-1, 2:]
    return free & near


def detect_frontiers(free, unknown, min_cells=1):
    """Return a list of (rows, cols) arrays, one per frontier, largest first."""
    edge = edge_cells(free, unknown).astype(np.uint8)
    n, labels = cv2.connectedComponents(edge, connectivity=8)
    if n <= 1:
        return []
    rows, cols = np.nonzero(labels)
    lab = labels[rows, cols]
    order = np.argsort(lab, kind="stable")
    rows, cols, lab = rows[order], cols[order], lab[order]
    bounds = np.searchsorted(lab, np.arange(1, n + 1))
    out = []
    for k in range(1, n):
        sl = slice(bounds[k - 1], bounds[k])
        if bounds[k] - bounds[k - 1] >= min_cells:
            out.append((rows[sl], cols[sl]))
    out.sort(key=lambda rc: -rc[0].size)
    return out
