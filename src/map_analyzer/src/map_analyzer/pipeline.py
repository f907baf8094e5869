"""The whole layout pipeline of thesis §4.3 (one function per step in the other modules).

predict_layout(grid, frontiers, params) -> LayoutResult, with per-step wall-clock timings.
Frontiers are given in the map frame; bad input raises MapError with a one-line reason.
"""
import math
import time
from dataclasses import dataclass, field

import numpy as np

from . import angular_clustering, areas, contour, faces, geometric_prediction, grid_image
from . import partial_rooms, representative_lines, room_clustering, spatial_clustering, wall_segments
from .face_graph import FaceGraph
from .frontier_assignment import FrontierCounts
from .grid_map import MapError
from .params import LayoutParams
from .room import Room


@dataclass
class Frontier:
    id: int
    points: np.ndarray  # (N, 2) map frame [m]


@dataclass
class LayoutResult:
    rooms: list
    contour: object                 # largest contour polygon, grid frame (None if none)
    gains: dict                     # frontier id -> m^2
    early_stop: bool
    timing: dict                    # step -> seconds, and "total"
    segments: np.ndarray = None
    lines: list = None
    internal: np.ndarray = None
    frontier_ids: list = field(default_factory=list)
    frontier_cells: list = field(default_factory=list)
    # The face arrangement as computed, in the analysed window (see _crop_window), and where
    # that window lies: `arrangement` gives it in the grid frame on first use (the node never
    # needs it, so a large map's label raster is not copied per call).
    window_arrangement: object = None
    window: tuple = (0, 0)          # (row, col) of the window's first cell in the grid
    grid_shape: tuple = None
    resolution: float = 1.0
    _arrangement: object = None

    @property
    def arrangement(self):
        if self._arrangement is None and self.window_arrangement is not None:
            self._arrangement = faces.translate_arrangement(self.window_arrangement, self.window,
                                                            self.grid_shape, self.resolution)
        return self._arrangement


class _Clock:
    def __init__(self):
        self.t0 = self.t = time.perf_counter()
        self.timing = {}

    def lap(self, name):
        now = time.perf_counter()
        self.timing[name] = self.timing.get(name, 0.0) + now - self.t
        self.t = now

    def done(self):
        self.timing["total"] = time.perf_counter() - self.t0
        return self.timing


def frontier_cells_of(grid, frontiers):
    """Map-frame frontier points -> per-frontier (rows, cols); raises MapError when outside/NaN."""
    cells, ids = [], []
    for fr in frontiers:
        pts = np.asarray(fr.points, dtype=float).reshape(-1, 2)
        if not np.all(np.isfinite(pts)):
            raise MapError("frontier %d has a non-finite point" % fr.id)
        r, c = grid.cells_of(grid.from_map(pts))
        if not np.all(grid.inside(r, c)):
            raise MapError("frontier %d has points outside the map" % fr.id)
        cells.append((r, c))
        ids.append(int(fr.id))
    if len(set(ids)) != len(ids):
        raise MapError("frontier ids are not unique")
    return cells, ids


def _crop_window(data, resolution, params):
    """Rows and columns of the grid the pipeline analyses: the known cells' bounding box grown
    by `window_margin` cells, or None for the whole grid (a SLAM map grows with
    slack around what is known, often several times the known part). Every step sees the
    same thing there: the faces live in the known box grown by `extent_margin` (§4.3.1,
    faces.working_extent), the doorway and wall probes reach 0.5 m beyond a wall, and the
    filters of the wall image are 1-3 cells wide; beyond the window all is unknown."""
    m = window_margin(resolution, params)
    known_rows = np.flatnonzero((data >= 0).any(axis=1))
    if known_rows.size == 0:
        return None
    known_cols = np.flatnonzero((data[known_rows[0]:known_rows[-1] + 1] >= 0).any(axis=0))
    h, w = data.shape
    r0, r1 = max(0, known_rows[0] - m), min(h, known_rows[-1] + 1 + m)
    c0, c1 = max(0, known_cols[0] - m), min(w, known_cols[-1] + 1 + m)
    if (r1 - r0) * (c1 - c0) >= 0.9 * h * w:
        return None  # little to gain; the whole grid, exactly as before
    return r0, r1, c0, c1


def window_margin(resolution, params):
    """Cells of unknown kept around the known part: the faces' margin or the 0.5 m reach of the
    wall probes (representative_lines), whichever is larger, plus two cells."""
    return int(math.ceil(max(params.extent_margin, 1.0) / resolution)) + 2


def predict_layout(grid, frontiers=(), params=None):
    p = params or LayoutParams()
    clock = _Clock()
    cells, ids = frontier_cells_of(grid, frontiers)
    res = grid.resolution
    window = _crop_window(grid.data, res, p)
    if window is None:
        r0 = c0 = 0
        data, wcells = grid.data, cells
    else:
        r0, r1, c0, c1 = window
        data = grid.data[r0:r1, c0:c1]
        # Frontier points outside the window lie outside every face (the extent is inside it).
        wcells = []
        for r, c in cells:
            inside = (r >= r0) & (r < r1) & (c >= c0) & (c < c1)
            wcells.append((r[inside] - r0, c[inside] - c0))
    result = _predict_window(data, res, wcells, ids, p, clock, (r0, c0), grid.data.shape)
    result.frontier_cells = cells
    return result


def _predict_window(data, res, cells, ids, p, clock, window, grid_shape):
    """The pipeline of §4.3 on `data`, the window at (row, col) `window` of a grid of
    `grid_shape` cells. Every step computes in the grid frame (metres from the grid's corner),
    exactly as on the whole grid; only image filters and cell look-ups use the window."""
    frame = (window, grid_shape)
    img = grid_image.grid_to_image(data, p.occupied_threshold)
    free = img == grid_image.FREE
    if not free.any():
        raise MapError("map has no free cells")
    img = grid_image.remove_speckle(img, int(p.speckle_max_area / (res * res)))
    unknown = img == grid_image.UNKNOWN
    clock.lap("grid_to_image")

    walls = wall_segments.wall_image(img, res, p)
    segs = wall_segments.detect_wall_segments(img, res, p, walls, frame=frame)
    clutter = wall_segments.clutter_mask(walls, unknown, res, p.clutter_max_length)
    if clutter.any() and len(segs):
        # Segments on furniture and columns are no walls (no direction, no line).
        segs = segs[wall_segments.segments_on(segs, clutter, res, frame) < 0.5]
    clock.lap("wall_segments")
    mask, polys = contour.explored_contour(img, res, origin=window)
    clock.lap("contour")

    if len(segs):
        seg_len = np.hypot(*(segs[:, 2:4] - segs[:, 0:2]).T)
        a_lab, a_cent = angular_clustering.cluster_directions(
            angular_clustering.segment_directions(segs), p.meanshift_bandwidth_deg, seg_len ** 2)
        a_lab = angular_clustering.select_directions(a_lab, a_cent, seg_len, p.direction_min_fraction,
                                                     p.direction_min_wall, p.meanshift_bandwidth_deg)
    else:
        a_lab, a_cent = np.zeros(0, dtype=int), np.zeros(0)
    clock.lap("angular_clustering")
    w_lab, w_ang = spatial_clustering.spatial_clusters(segs, a_lab, a_cent, p.spatial_cluster_distance,
                                                      p.collinear_distance, p.spatial_bridge_length)
    clock.lap("spatial_clustering")
    lines = representative_lines.representative_lines(segs, w_lab, w_ang, a_cent, p.min_wall_length,
                                                      p.door_width, (walls > 0) & ~clutter, res,
                                                      p.line_wall_band, p.line_wall_min_run, p.line_offset_window,
                                                      unknown, frame=frame)
    clock.lap("representative_lines")

    extent = faces.working_extent(~unknown, res, p.extent_margin, frame)
    arr = faces.build_arrangement(lines, extent, img.shape, res, window)
    internal, _ = faces.classify_faces(arr, mask, p.face_overlap_threshold, res, window)
    clock.lap("faces")

    groups = room_clustering.cluster_rooms(arr, internal, p.room_dbscan_eps)
    free_per_face = np.bincount(arr.labels[free & (arr.labels >= 0)], minlength=arr.n_faces) * res * res
    rooms = [Room(faces=set(g.tolist())) for g in groups if free_per_face[g].sum() >= p.min_room_area]
    clock.lap("room_clustering")

    counts = FrontierCounts(arr, cells)
    face_front, _ = counts.assign(p.frontier_threshold)
    graph = FaceGraph(arr)
    partial_rooms.identify_partial_rooms(rooms, face_front, counts)
    partial_rooms.extend_with_frontier_faces(rooms, face_front, graph, p.room_dbscan_eps)
    clock.lap("partial_rooms")

    geometric_prediction.predict_rooms(rooms, arr, graph, p)
    clock.lap("geometric_prediction")

    unk_pf, out_pf = areas.face_cell_counts(arr, unknown, mask)
    areas.fill_room_geometry(rooms, arr, unk_pf, out_pf, res)
    gains = areas.frontier_gains(rooms, ids)
    stop = areas.early_stop(rooms, p.early_stop_threshold)
    contour_poly = polys[0] if polys else None
    clock.lap("areas")
    return LayoutResult(rooms=rooms, contour=contour_poly, gains=gains, early_stop=stop,
                        timing=clock.done(), segments=segs, lines=lines, internal=internal, frontier_ids=ids,
                        window_arrangement=arr, window=window, grid_shape=grid_shape, resolution=res)



def polygon_rings(poly):
    """Exterior ring(s) of a Polygon or MultiPolygon as (N, 2) arrays without the closing point."""
    if poly is None or poly.is_empty:
        return []
    geoms = getattr(poly, "geoms", [poly])
    return [np.asarray(g.exterior.coords)[:-1] for g in sorted(geoms, key=lambda g: -g.area)]


def main_ring(poly):
    rings = polygon_rings(poly)
    return rings[0] if rings else np.zeros((0, 2))


def finite_params(params):
    for k, v in params.to_dict().items():
        if isinstance(v, float) and not math.isfinite(v):
            raise MapError("parameter %s is not finite" % k)


def auto_frontiers(grid, params=None):
    """Frontiers detected on the map itself (for the offline tool), ids 0..n-1, largest first."""
    from .frontier_detection import detect_frontiers
    p = params or LayoutParams()
    img = grid_image.grid_to_image(grid.data, p.occupied_threshold)
    out = []
    for k, (r, c) in enumerate(detect_frontiers(img == grid_image.FREE, img == grid_image.UNKNOWN)):
        centres = np.column_stack([(c + 0.5) * grid.resolution, (r + 0.5) * grid.resolution])
        out.append(Frontier(k, grid.to_map(centres)))
    return out
