"""Step 4b (thesis §4.3.1): one representative line per wall cluster.

The line has the cluster's direction alpha and passes through the median of the segments'
midpoints (their offsets across the line) in the thesis. Canny gives two edges per wall, one on each side,
so a plain median lands on one face of the wall; here the length-weighted midhinge (mean of
the weighted 25th and 75th percentiles) is used: as robust as the median to a few clutter
segments, and it puts a two-sided wall's line on the wall's centre. Each line also keeps the union of its segments'
projections (the stretches where a wall was observed), used for the wall-coverage weight
w(o, o') of §4.3.1 and for Upsilon in §4.3.4.

Gaps in a wall no wider than a door (`door_width`) whose two ends are free-standing jambs
count as covered: a doorway in a wall is still the boundary between two rooms. Where a gap
ends on a wall crossing the line (the line of a room wall crossing a corridor: walls beside
the gap's end on both sides), the gap is open space and stays uncovered. Without this, an edge of the face arrangement that
happens to lie in a doorway has zero coverage, and DBSCAN (single linkage through such an
edge) merges the two rooms; the thesis's pure coverage weight has that weakness.

Hough only returns segments with `hough_vote_length` of edge support, so the short wall pieces
that frame doorways are missed: the 0.3 m piece of wall between two doors side by side, the jambs of
open-fronted cubicles, the end of a partition wall meeting the line. Their gaps then look wider
than a door (two doors and the wall piece between them: 2.3 m) or end nowhere, and the rooms merge
(most unmatched rooms of the laser-traced plans). So the observed wall of a line (§4.3.1's
coverage) is also read off the occupancy grid: runs of wall cells within `band` of the line
(the line is the wall's centre) are added to the segments' projections, then doorways are
closed. A run counts when wall stands beside it (a wall meeting or crossing the line) or when it
is a free-standing piece of this wall: at least `min_run` long and no thicker than the line's
own wall; a pillar on the line is thicker (furniture and columns are taken out before, see
wall_segments.clutter_mask).

With those runs, the line of a room wall that crosses a corridor has intervals on both corridor
walls, and a corridor wall with a door close to the junction is free 0.4 m off the line on that
side: the crossing looked like two jambs and the corridor was cut. A gap is therefore not closed
when both its ends lie on walls crossing the line near it (probed from just beyond the line's
own wall); one such end is a door next to a wall corner and is closed.

The line passes through the weighted midhinge of the segments in the densest `window` of
offsets (one wall seen on both faces): a cluster may still chain walls a few tenths of a metre
apart (staggered partitions, a long wall drawn at slightly different offsets), and a line
between them fits neither.
"""
from dataclasses import dataclass, field

import numpy as np

from .grid_image import as_grid
from .spatial_clustering import line_normal


@dataclass
class WallLine:
    alpha: float                 # direction [rad], [0, pi)
    offset: float                # n . p = offset, n = (-sin a, cos a) [m]
    intervals: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # covered [t0, t1] along u
    length: float = 0.0          # covered length [m]

    @property
    def direction(self):
        return np.array([np.cos(self.alpha), np.sin(self.alpha)])

    @property
    def normal(self):
        return line_normal(self.alpha)

    def covered_length(self, t0, t1):
        """Observed-wall length inside [t0, t1] along the line (vectorized over arrays)."""
        t0 = np.atleast_1d(np.asarray(t0, dtype=float))
        t1 = np.atleast_1d(np.asarray(t1, dtype=float))
        lo, hi = np.minimum(t0, t1), np.maximum(t0, t1)
        if len(self.intervals) == 0:
            return np.zeros_like(lo)
        a = self.intervals[:, 0][None, :]
        b = self.intervals[:, 1][None, :]
        return np.clip(np.minimum(hi[:, None], b) - np.maximum(lo[:, None], a), 0, None).sum(axis=1)


def _clip(idx, n):
    """np.clip(idx, 0, n - 1) for integer arrays, without np.clip's Python-level argument checks
    (~5 % of the whole call's profiled time on the env03 laser tour, doc/measurements/2026-12-18-layout-latency.md)."""
    return np.minimum(np.maximum(idx, 0), n - 1)


_LINSPACE = {}


def _linspace(a, b, n):
    """np.linspace(a, b, n), computed once per (a, b, n): these are constants of the probes."""
    key = (a, b, n)
    if key not in _LINSPACE:
        if len(_LINSPACE) > 512:
            _LINSPACE.clear()
        _LINSPACE[key] = np.linspace(a, b, n)
        _LINSPACE[key].setflags(write=False)
    return _LINSPACE[key]


def _group_medians(values, sizes):
    """np.median of each consecutive group of `sizes` values (0.0 for an empty group), at once:
    the same middle element, or the same mean of the two middle ones, (a + b) / 2."""
    out = np.zeros(len(sizes))
    sizes = np.asarray(sizes)
    if values.size == 0:
        return out
    group = np.repeat(np.arange(len(sizes)), sizes)
    v = values[np.lexsort((values, group))]
    start = np.cumsum(sizes) - sizes
    ok = sizes > 0
    lo = start + (sizes - 1) // 2
    hi = start + sizes // 2
    out[ok] = (v[lo[ok]] + v[hi[ok]]) / 2.0
    return out


def _densest_window(values, weights, width):
    """Mask of the values in the window of `width` holding the most weight."""
    order = np.argsort(values)
    v, cw = values[order], np.concatenate([[0.0], np.cumsum(weights[order])])
    hi = np.searchsorted(v, v + width, side="right")
    best = int(np.argmax(cw[hi] - cw[np.arange(v.size)]))
    keep = np.zeros(v.size, dtype=bool)
    keep[order[best:hi[best]]] = True
    return keep


def _weighted_midhinge(values, weights):
    order = np.argsort(values)
    v = values[order]
    cw = np.cumsum(weights[order])
    q = lambda f: v[min(len(v) - 1, np.searchsorted(cw, f * cw[-1]))]
    return 0.5 * (q(0.25) + q(0.75))


def _walled_sides(points, normal, direction, occ, resolution, near, far, half=0.3):
    """(N, 2) bools: wall cells on the - and + side of the line beside each point (within
    `half` along it), between `near[side]` and `far` across."""
    points = np.atleast_2d(points)
    h, w = occ.shape
    ks = _linspace(-half, half, 7)
    out = np.zeros((len(points), 2), dtype=bool)
    for j, (side, e) in enumerate(((-1.0, near[0]), (1.0, near[1]))):
        d = np.arange(e, far + 1e-9, resolution)
        if d.size == 0:
            d = np.array([e])
        off = side * np.repeat(d, ks.size)
        along = np.tile(ks, d.size)
        rel = off[:, None] * normal[None, :] + along[:, None] * direction[None, :]       # (K, 2)
        pts = points[:, None, :] + rel[None, :, :]                                        # (N, K, 2)
        c = np.floor(pts[..., 0] / resolution).astype(int)
        r = np.floor(pts[..., 1] / resolution).astype(int)
        ok = (r >= 0) & (r < h) & (c >= 0) & (c < w)
        out[:, j] = (occ[_clip(r, h), _clip(c, w)] & ok).any(axis=1)
    return out


def _is_jamb(points, normal, direction, occ, resolution, probe=0.4, half=0.3):
    """False when a wall crosses the line at the point (wall cells beside it on both sides).

    A gap ending on a wall that crosses the line is open space (the line of a room wall
    crossing a corridor); a door jamb, even one next to a T-junction with a partition wall on
    one side, has free space on at least one side. Vectorized over (N, 2) points.
    """
    return ~_walled_sides(points, normal, direction, occ, resolution, (probe, probe), probe, half).all(axis=1)


def _crossed_near(points, normal, direction, occ, resolution, own, probe=0.4):
    """A wall crosses the line at the point when probed from just beyond the line's own wall
    (`own`, see wall_extent) out to `probe`: also when it stops within `probe` on one side
    (a corridor wall with a door close to the junction, a thick wall's overhang)."""
    near = (own[0] + resolution, own[1] + resolution)
    return _walled_sides(points, normal, direction, occ, resolution, near, probe).all(axis=1)


def wall_extent(iv, alpha, offset, occ, resolution, reach=0.5, stat=np.median):
    """Median (`stat`) distance from the line to the far edge of its own wall, on the - and
    + side, over the covered stretches: the run of wall cells across the line that contains the
    line or starts within a cell of it (the line runs along the wall's centre, or along one
    face of it when only that face was seen)."""
    if len(iv) == 0:
        return 0.0, 0.0
    t = np.concatenate([np.arange(a, b, resolution) for a, b in iv])
    if t.size == 0:
        return 0.0, 0.0
    if t.size > 100:
        t = t[_linspace(0, t.size - 1, 100).astype(int)]
    e_minus, e_plus = _extent_samples(t, alpha, offset, occ, resolution, reach)
    return float(stat(e_minus)), float(stat(e_plus))


def _extent_samples(t, alpha, offset, occ, resolution, reach=0.5):
    """Per position t along the line: the own wall's extent on the - and + side (wall_extent)."""
    u = np.array([np.cos(alpha), np.sin(alpha)])
    n = line_normal(alpha)
    h, w = occ.shape
    step = 0.5 * resolution
    m = int(reach / step)
    ks = np.arange(-m, m + 1) * step                                   # across, 0 on the line
    q = t[:, None, None] * u + (offset + ks)[None, :, None] * n
    c = _clip(np.floor(q[..., 0] / resolution).astype(int), w)
    r = _clip(np.floor(q[..., 1] / resolution).astype(int), h)
    o = occ[r, c]                                                      # (T, 2m+1)
    starts = o.copy()
    starts[:, 1:] &= ~o[:, :-1]                                         # a run starts after a free cell
    run_id = np.cumsum(starts, axis=1) * o                              # 0 on free cells
    j = np.arange(o.shape[1])
    dist = np.where(o & (np.abs(j - m) <= 2)[None, :], np.abs(j - m)[None, :], 99)
    j0 = np.argmin(dist, axis=1)
    found = dist[np.arange(o.shape[0]), j0] < 99
    eq = run_id == run_id[np.arange(o.shape[0]), j0][:, None]
    lo = np.argmax(eq, axis=1)
    hi = o.shape[1] - 1 - np.argmax(eq[:, ::-1], axis=1)
    e_minus = np.where(found, np.maximum(0, m - lo) * step, 0.0)
    e_plus = np.where(found, np.maximum(0, hi - m) * step, 0.0)
    return e_minus, e_plus


def _walled_beside(runs, alpha, offset, occ, resolution, probe=0.4):
    """Per stretch [t0, t1] of the line: is there wall `probe` metres off the line beside it
    (within 0.1 m of its ends along the line), on either side?"""
    u = np.array([np.cos(alpha), np.sin(alpha)])
    n = line_normal(alpha)
    f = _linspace(0.0, 1.0, 7)
    ks = (runs[:, :1] - 0.1) + f[None, :] * (runs[:, 1:2] - runs[:, :1] + 0.2)     # (R, 7)
    h, w = occ.shape
    out = np.zeros(len(runs), dtype=bool)
    for side in (-1.0, 1.0):
        pts = ks[..., None] * u + (offset + side * probe) * n                     # (R, 7, 2)
        c = np.floor(pts[..., 0] / resolution).astype(int)
        r = np.floor(pts[..., 1] / resolution).astype(int)
        ok = (r >= 0) & (r < h) & (c >= 0) & (c < w)
        out |= (occ[_clip(r, h), _clip(c, w)] & ok).any(axis=1)
    return out


def occupied_runs(alpha, offset, occ, resolution, band, min_run, own=None, box=None):
    """Stretches [t0, t1] of the line with wall cells within `band` across (see the module doc).

    A run with wall beside it (probed off the line on either side) is a wall meeting or
    crossing the line and counts. A free-standing run counts when it is a piece of this wall:
    at least `min_run` long and no thicker than the line's own wall (`own`, see wall_extent);
    a column or a piece of furniture standing on the line is thicker, or shorter.
    """
    h, w = occ.shape
    u = np.array([np.cos(alpha), np.sin(alpha)])
    n = line_normal(alpha)
    # Walls are known cells: only the line's stretch in `box` (the known cells' bounding box,
    # grown by the band) can hold any.
    x0, y0, x1, y1 = (0.0, 0.0, w * resolution, h * resolution) if box is None else box
    step = 0.5 * resolution
    # Samples on the grid of the whole map's stretch of the line (the same samples with or
    # without the box), from the box's first one.
    t_map = (np.array([[0.0, 0.0], [w, 0.0], [0.0, h], [w, h]]) * resolution @ u).min()
    tc = np.array([[x0, y0], [x1, y0], [x0, y1], [x1, y1]]) @ u
    k0, k1 = int(np.floor((tc.min() - t_map) / step)), int(np.ceil((tc.max() - t_map) / step))
    t = t_map + step * np.arange(max(0, k0), k1 + 2)
    pts = t[:, None] * u[None, :] + offset * n[None, :]
    inside = (pts[:, 0] >= x0) & (pts[:, 0] < x1) & (pts[:, 1] >= y0) & (pts[:, 1] < y1)
    t, pts = t[inside], pts[inside]
    if t.size == 0:
        return np.zeros((0, 2))
    ks = np.arange(-band, band + 1e-9, step)
    q = pts[:, None, :] + ks[None, :, None] * n[None, None, :]
    c = _clip(np.floor(q[..., 0] / resolution).astype(int), w)
    r = _clip(np.floor(q[..., 1] / resolution).astype(int), h)
    walled = occ[r, c].any(axis=1)
    if not walled.any():
        return np.zeros((0, 2))
    d = np.diff(np.concatenate([[0], walled.astype(np.int8), [0]]))
    starts, ends = np.flatnonzero(d == 1), np.flatnonzero(d == -1) - 1
    t0, t1 = t[starts] - 0.5 * step, t[ends] + 0.5 * step
    # A one-cell hole is not a gap: a run joins the previous one when it starts within a cell
    # of its end (the previous run's own end, also after joins).
    head = np.concatenate([[True], t0[1:] - t1[:-1] > resolution])
    last = np.concatenate([np.flatnonzero(head)[1:] - 1, [len(t0) - 1]])
    runs = np.column_stack([t0[head], t1[last]])
    own = (band, band) if own is None else own
    keep = _walled_beside(runs, alpha, offset, occ, resolution)
    cand = np.flatnonzero(~keep & (runs[:, 1] - runs[:, 0] >= min_run))
    if cand.size:
        # Thickness of each free-standing candidate: median extents over its own samples.
        ts = [np.arange(runs[i, 0], runs[i, 1], resolution) for i in cand]
        sizes = np.array([x.size for x in ts])
        e_minus, e_plus = _extent_samples(np.concatenate(ts), alpha, offset, occ, resolution)
        thin = (_group_medians(e_minus, sizes) <= max(own[0], band) + 2 * resolution) & \
            (_group_medians(e_plus, sizes) <= max(own[1], band) + 2 * resolution)
        keep[cand[thin]] = True
    return runs[keep]


def close_doorways(iv, alpha, offset, max_gap, occ, resolution, own=None, blocked=None):
    """Merge consecutive covered intervals separated by a doorway (see the module doc): a gap
    of at most `max_gap` whose ends are both jambs, and not both on walls crossing the line
    near it (a corridor crossed by the line of a room wall, doors close to the junctions).
    The tests look at `blocked` (default `occ`): the pipeline passes wall or unknown cells, so
    a jamb needs free space seen beside it and a corridor junction half seen on a partial map
    is not taken for a doorway."""
    if len(iv) < 2 or max_gap <= 0 or occ is None:
        return iv
    u = np.array([np.cos(alpha), np.sin(alpha)])
    n = line_normal(alpha)
    own = wall_extent(iv, alpha, offset, occ, resolution) if own is None else own
    blocked = occ if blocked is None else blocked
    # Intervals are disjoint and sorted, so every gap lies between iv[i, 1] and iv[i + 1, 0]
    # whatever was merged before it; all narrow gaps are tested at once.
    lo, hi = iv[:-1, 1], iv[1:, 0]
    close = hi - lo <= max_gap
    idx = np.flatnonzero(close)
    if idx.size:
        pa = lo[idx, None] * u + offset * n
        pb = hi[idx, None] * u + offset * n
        ok = _is_jamb(pa, n, u, blocked, resolution) & _is_jamb(pb, n, u, blocked, resolution)
        ok &= ~(_crossed_near(pa, n, u, blocked, resolution, own) & _crossed_near(pb, n, u, blocked, resolution, own))
        close[idx] = ok
    out = [list(iv[0])]
    for (a, b), c in zip(iv[1:], close):
        if c:
            out[-1][1] = max(out[-1][1], b)
        else:
            out.append([a, b])
    return np.array(out)


def _union(intervals):
    if len(intervals) == 0:
        return np.zeros((0, 2))
    iv = intervals[np.argsort(intervals[:, 0])]
    out = [list(iv[0])]
    for a, b in iv[1:]:
        if a <= out[-1][1]:
            out[-1][1] = max(out[-1][1], b)
        else:
            out.append([a, b])
    return np.array(out)


def representative_lines(segments, wall_labels, wall_angle_ids, centres, min_wall_length, door_width=0.0,
                         occ=None, resolution=0.1, band=0.0, min_run=0.2, window=0.45, unknown=None, frame=None):
    """Build the WallLine of every wall cluster whose covered length reaches min_wall_length
    (by its segments); with `band` > 0 the wall cells along the line add to its intervals.
    `unknown`: unknown cells, wall for the doorway tests (close_doorways). `frame` = ((row, col),
    grid shape) when the images are a window of the grid; the lines are in the grid frame."""
    lines = []
    if len(segments) == 0:
        return lines
    blocked = occ | unknown if (occ is not None and unknown is not None) else occ
    box = None
    (r0, c0), shape = ((0, 0), None if occ is None else occ.shape) if frame is None else frame
    if occ is not None and unknown is not None and (~unknown).any():
        rr, cc = np.nonzero(~unknown)
        rr, cc = rr + r0, cc + c0
        m = band + resolution
        box = (max(0.0, cc.min() * resolution - m), max(0.0, rr.min() * resolution - m),
               min(shape[1] * resolution, (cc.max() + 1) * resolution + m),
               min(shape[0] * resolution, (rr.max() + 1) * resolution + m))
    if frame is not None and occ is not None:
        # The window of the grid (pipeline._crop_window) read as the grid: unknown beyond it.
        occ = as_grid(occ, frame, False)
        blocked = as_grid(blocked, frame, True)
    mids = 0.5 * (segments[:, 0:2] + segments[:, 2:4])
    seg_len = np.hypot(*(segments[:, 2:4] - segments[:, 0:2]).T)
    for w_id, a_id in enumerate(wall_angle_ids):
        idx = np.flatnonzero(wall_labels == w_id)
        if idx.size == 0:
            continue
        alpha = float(centres[a_id])
        n = line_normal(alpha)
        u = np.array([np.cos(alpha), np.sin(alpha)])
        off = mids[idx] @ n
        # Through the wall holding most of the cluster's length, not between chained walls.
        win = _densest_window(off, seg_len[idx], window) if window > 0 else np.ones(off.size, dtype=bool)
        offset = float(_weighted_midhinge(off[win], seg_len[idx][win]))
        t = np.column_stack([segments[idx, 0:2] @ u, segments[idx, 2:4] @ u])
        iv = _union(np.sort(t, axis=1))
        covered = float((iv[:, 1] - iv[:, 0]).sum())
        if covered >= min_wall_length:
            own = wall_extent(iv, alpha, offset, occ, resolution) if occ is not None else (0.0, 0.0)
            if band > 0 and occ is not None:
                runs = occupied_runs(alpha, offset, occ, resolution, max(band, 0.5 * resolution), min_run, own, box)
                iv = _union(np.vstack([iv, runs]))
            lines.append(WallLine(alpha, offset, close_doorways(iv, alpha, offset, door_width, occ, resolution, own,
                                                                blocked), covered))
    return lines
