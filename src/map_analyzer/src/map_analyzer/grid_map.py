"""An occupancy grid with its geometry, independent of ROS messages.

Cells follow nav_msgs/OccupancyGrid: row-major, row 0 at the origin (bottom), values
0..100, -1 unknown. The pipeline works in the *grid frame* (metres from the grid's
bottom-left corner, axes along columns/rows); `to_map` / `from_map` convert to the map
frame through the origin pose (x, y, yaw), so rotated origins are handled too.
"""
import math

import numpy as np


class MapError(ValueError):
    """The map or the request is unusable; the message says why."""


class GridMap:
    def __init__(self, data, resolution, origin=(0.0, 0.0, 0.0)):
        data = np.asarray(data)
        if data.ndim != 2 or data.shape[0] < 2 or data.shape[1] < 2:
            raise MapError("map must be a 2-D grid of at least 2x2 cells, got shape %s" % (data.shape,))
        if not (isinstance(resolution, (int, float, np.floating)) and math.isfinite(resolution) and resolution > 0):
            raise MapError("map resolution must be a positive finite number, got %r" % (resolution,))
        if len(origin) != 3 or not all(math.isfinite(float(v)) for v in origin):
            raise MapError("map origin must be finite (x, y, yaw), got %r" % (origin,))
        if data.dtype != np.int8:
            if data.min() < -1 or data.max() > 100:
                raise MapError("occupancy values must be in -1..100")
            data = data.astype(np.int8)
        self.data = data
        self.resolution = float(resolution)
        self.origin = tuple(float(v) for v in origin)
        self._c = math.cos(self.origin[2])
        self._s = math.sin(self.origin[2])

    @property
    def height(self):
        return self.data.shape[0]

    @property
    def width(self):
        return self.data.shape[1]

    @classmethod
    def from_msg_fields(cls, width, height, resolution, data, origin):
        """From OccupancyGrid fields; raises MapError on inconsistent sizes."""
        if width <= 0 or height <= 0:
            raise MapError("empty map (width %d, height %d)" % (width, height))
        arr = np.frombuffer(bytes(data), dtype=np.int8) if isinstance(data, (bytes, bytearray)) \
            else np.asarray(data, dtype=np.int16)
        if arr.size != width * height:
            raise MapError("map data has %d cells but width*height = %d" % (arr.size, width * height))
        if arr.min() < -1 or arr.max() > 100:
            raise MapError("occupancy values must be in -1..100")
        return cls(arr.astype(np.int8).reshape(height, width), resolution, origin)

    def to_map(self, pts):
        """Grid-frame metres (N, 2) -> map-frame metres (N, 2)."""
        pts = np.asarray(pts, dtype=float).reshape(-1, 2)
        x = self.origin[0] + self._c * pts[:, 0] - self._s * pts[:, 1]
        y = self.origin[1] + self._s * pts[:, 0] + self._c * pts[:, 1]
        return np.column_stack([x, y])

    def from_map(self, pts):
        """Map-frame metres (N, 2) -> grid-frame metres (N, 2)."""
        pts = np.asarray(pts, dtype=float).reshape(-1, 2)
        dx = pts[:, 0] - self.origin[0]
        dy = pts[:, 1] - self.origin[1]
        return np.column_stack([self._c * dx + self._s * dy, -self._s * dx + self._c * dy])

    def cells_of(self, grid_pts):
        """Grid-frame metres -> (row, col) integer cells (may be outside the grid)."""
        grid_pts = np.asarray(grid_pts, dtype=float).reshape(-1, 2)
        cols = np.floor(grid_pts[:, 0] / self.resolution).astype(np.int64)
        rows = np.floor(grid_pts[:, 1] / self.resolution).astype(np.int64)
        return rows, cols

    def inside(self, rows, cols):
        return (rows >= 0) & (rows < self.height) & (cols >= 0) & (cols < self.width)
