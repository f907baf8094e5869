"""Step 4b (thesis §4.3.1): one representative line per wall cluster.

The line has the cluster's direction alpha and passes through the median of the segments'
midpoints (their offsets across the line). Canny gives two edges per wall, one on each side,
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
"""
from dataclasses import dataclass, field

import numpy as np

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


def _weighted_midhinge(values, weights):
    order = np.argsort(values)
    v = values[order]
    cw = np.cumsum(weights[order])
    q = lambda f: v[min(len(v) - 1, np.searchsorted(cw, f * cw[-1]))]
    return 0.5 * (q(0.25) + q(0.75))


def _is_jamb(point, normal, direction, occ, resolution, probe=0.4, half=0.3):
    """False when a wall crosses the line at `point` (wall cells beside it on both sides).

    A gap ending on a wall that crosses the line is open space (the line of a room wall
    crossing a corridor); a door jamb, even one next to a T-junction with a partition wall on
    one side, has free space on at least one side.
    """
    h, w = occ.shape
    ks = np.linspace(-half, half, 7)
    walled = []
    for side in (-1.0, 1.0):
        pts = point[None, :] + side * probe * normal[None, :] + ks[:, None] * direction[None, :]
        c = np.floor(pts[:, 0] / resolution).astype(int)
        r = np.floor(pts[:, 1] / resolution).astype(int)
        ok = (r >= 0) & (r < h) & (c >= 0) & (c < w)
        walled.append(bool(occ[r[ok], c[ok]].any()))
    return not (walled[0] and walled[1])


def close_doorways(iv, alpha, offset, max_gap, occ, resolution):
    """Merge consecutive covered intervals separated by a doorway (see the module doc)."""
    if len(iv) < 2 or max_gap <= 0 or occ is None:
        return iv
    u = np.array([np.cos(alpha), np.sin(alpha)])
    n = line_normal(alpha)
    out = [list(iv[0])]
    for a, b in iv[1:]:
        gap_lo = out[-1][1]
        if a - gap_lo <= max_gap and _is_jamb(gap_lo * u + offset * n, n, u, occ, resolution) \
                and _is_jamb(a * u + offset * n, n, u, occ, resolution):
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
                         occ=None, resolution=0.1):
    """Build the WallLine of every wall cluster whose covered length reaches min_wall_length."""
    lines = []
    if len(segments) == 0:
        return lines
    mids = 0.5 * (segments[:, 0:2] + segments[:, 2:4])
    seg_len = np.hypot(*(segments[:, 2:4] - segments[:, 0:2]).T)
    for w_id, a_id in enumerate(wall_angle_ids):
        idx = np.flatnonzero(wall_labels == w_id)
        if idx.size == 0:
            continue
        alpha = float(centres[a_id])
        n = line_normal(alpha)
        u = np.array([np.cos(alpha), np.sin(alpha)])
        offset = float(_weighted_midhinge(mids[idx] @ n, seg_len[idx]))
        t = np.column_stack([segments[idx, 0:2] @ u, segments[idx, 2:4] @ u])
        iv = _union(np.sort(t, axis=1))
        covered = float((iv[:, 1] - iv[:, 0]).sum())
        if covered >= min_wall_length:
            lines.append(WallLine(alpha, offset, close_doorways(iv, alpha, offset, door_width, occ, resolution),
                                  covered))
    return lines
