"""Which free cells a 360° laser of range R sees from a viewpoint: ray casting on the ground-truth grid.

Rays are dense enough that neighbouring rays are at most one cell apart at the full range,
and march in steps of STEP_CELLS of a cell, stopping at the first non-free cell, so no ray
passes through a wall.
"""
import math

import numpy as np

STEP_CELLS = 0.3


def ray_count(range_cells):
    return max(16, int(math.ceil(2.0 * math.pi * range_cells)))


class VisibilityCaster:
    """Casts from many viewpoints over one grid; the ray pattern is computed once."""

    def __init__(self, free, range_cells):
        self.rows, self.cols = free.shape
        # One blocked border around the grid: rays leaving the map stop there, no bounds checks needed.
        self.padded = np.zeros((self.rows + 2, self.cols + 2), dtype=bool)
        self.padded[1:-1, 1:-1] = free
        angles = np.linspace(0.0, 2.0 * math.pi, ray_count(range_cells), endpoint=False)
        steps = np.arange(0.0, range_cells, STEP_CELLS)
        self.dx = (np.cos(angles)[:, None] * steps[None, :]).astype(np.float32)
        self.dy = (np.sin(angles)[:, None] * steps[None, :]).astype(np.float32)
        self.step_index = np.arange(len(steps))[None, :]

    def visible(self, row, col):
        """Flat indices (row * cols + col) of the free cells seen from the centre of (row, col)."""
        ci = np.floor(np.clip(col + 1.5 + self.dx, 0, self.cols + 1)).astype(np.int32)
        ri = np.floor(np.clip(row + 1.5 + self.dy, 0, self.rows + 1)).astype(np.int32)
        open_cell = self.padded[ri, ci]
        # A ray sees up to (not through) its first blocked sample.
        blocked = ~open_cell
        first_blocked = np.where(blocked.any(axis=1), blocked.argmax(axis=1), blocked.shape[1])
        seen = self.step_index < first_blocked[:, None]
        flat = (ri[seen] - 1) * self.cols + (ci[seen] - 1)
        return np.unique(flat)
