"""Step 4 (thesis §4.3.1): spatial clustering inside each angular cluster.

Segments of one angular cluster (direction alpha) are represented by the offset of the
line of direction alpha through their midpoint; in the thesis two segments whose lines are
closer than the threshold (0.9 m, about a doorway) are in the same wall cluster, chained
(single linkage). That rule alone also chains *staggered* walls, e.g. the partition walls of
two rows of rooms 0.8 m apart, into one wall whose representative line then fits neither.
Here a pair closer than the threshold is joined only when the two segments overlap along the
wall (the two faces of one wall, a wall and its clutter), or when they are closer than
`collinear_distance` across (pieces of one wall on both sides of a door). Components of
that pair graph are the wall clusters.

Single linkage also chains walls through *short* segments: on the laser-traced plans the end of
every thick wall piece (0.3 m across) is a short segment in the perpendicular direction, and a
dashed wall leaves one every metre, at offsets spread between the walls it ends near; a chain of
them joined two walls 2.7 m apart into one cluster, whose single line then fits neither and the
rooms between them merge. So a segment shorter than `bridge_length` joins at most one wall: the
cluster of the longer segment nearest across among those it joins by the rule above; short
segments that join no longer one form clusters among themselves (a stack of end caps projects onto a few
tenths of a metre, under `min_wall_length`, and is dropped).
"""
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components


def line_normal(alpha):
    return np.array([-np.sin(alpha), np.cos(alpha)])


def _pairs(segs, alpha, distance, collinear):
    """Pairs (a, b) of segments that join by the rule above, and their offsets across."""
    u = np.array([np.cos(alpha), np.sin(alpha)])
    mids = 0.5 * (segs[:, 0:2] + segs[:, 2:4])
    off = mids @ line_normal(alpha)
    t = np.sort(np.column_stack([segs[:, 0:2] @ u, segs[:, 2:4] @ u]), axis=1)
    order = np.argsort(off)
    rows, cols = [], []
    # Only pairs within `distance` across can join: a sweep over the sorted offsets.
    for k in range(1, len(segs)):
        a, b = order[:-k], order[k:]
        close = off[b] - off[a] <= distance
        if not close.any():
            break
        a, b = a[close], b[close]
        overlap = np.minimum(t[a, 1], t[b, 1]) - np.maximum(t[a, 0], t[b, 0]) > 0
        join = overlap | (off[b] - off[a] <= collinear)
        rows.append(a[join])
        cols.append(b[join])
    if rows:
        return np.concatenate(rows), np.concatenate(cols), off
    return np.zeros(0, dtype=int), np.zeros(0, dtype=int), off


def _graph_components(n, r, c):
    g = coo_matrix((np.ones(r.size), (r, c)), shape=(n, n))
    return connected_components(g, directed=False)[1]


def _components(segs, alpha, distance, collinear, bridge_length=0.0):
    n = len(segs)
    r, c, off = _pairs(segs, alpha, distance, collinear)
    if bridge_length <= 0 or r.size == 0:
        return _graph_components(n, r, c)
    length = np.hypot(*(segs[:, 2:4] - segs[:, 0:2]).T)
    long_ = length >= bridge_length
    both = long_[r] & long_[c]
    comp = _graph_components(n, r[both], c[both])   # walls of long segments only
    # Each short segment joins the cluster of its nearest long partner (across), if any.
    mixed = long_[r] != long_[c]
    s = np.where(long_[r[mixed]], c[mixed], r[mixed])
    lg = np.where(long_[r[mixed]], r[mixed], c[mixed])
    attached = np.zeros(n, dtype=bool)
    if s.size:
        gap = np.abs(off[s] - off[lg])
        order = np.lexsort((lg, gap, s))               # per short segment, nearest long first
        s, lg = s[order], lg[order]
        first = np.ones(s.size, dtype=bool)
        first[1:] = s[1:] != s[:-1]
        comp[s[first]] = comp[lg[first]]
        attached[s[first]] = True
    # The remaining short segments cluster among themselves.
    free = ~long_ & ~attached
    sel = free[r] & free[c]
    rest = np.flatnonzero(free)
    if rest.size:
        pos = np.full(n, -1)
        pos[rest] = np.arange(rest.size)
        sub = _graph_components(rest.size, pos[r[sel]], pos[c[sel]])
        comp[rest] = comp.max() + 1 + sub
    return np.unique(comp, return_inverse=True)[1]


def spatial_clusters(segments, labels, centres, distance, collinear_distance=None, bridge_length=0.0):
    """Wall-cluster label per segment (-1 for segments of dropped directions) and, per wall
    cluster, the id of its angular cluster. Without collinear_distance and bridge_length: the
    thesis rule."""
    n = len(segments)
    wall = np.full(n, -1, dtype=int)
    wall_angle_id = []
    next_id = 0
    for a_id, alpha in enumerate(centres):
        idx = np.flatnonzero(labels == a_id)
        if idx.size == 0:
            continue
        if collinear_distance is None:
            collinear = distance  # every pair within the threshold joins
        else:
            collinear = collinear_distance
        comp = _components(segments[idx], alpha, distance, collinear, bridge_length)
        k = comp.max() + 1
        wall[idx] = comp + next_id
        wall_angle_id.extend([a_id] * k)
        next_id += k
    return wall, np.array(wall_angle_id, dtype=int)
