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
"""
import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components


def line_normal(alpha):
    return np.array([-np.sin(alpha), np.cos(alpha)])


def _components(segs, alpha, distance, collinear):
    n = len(segs)
    u = np.array([np.cos(alpha), np.sin(alpha)])
    mids = 0.5 * (segs[:, 0:2] + segs[:, 2:4])
    off = mids @ line_normal(alpha)
    t = np.sort(np.column_stack([segs[:, 0:2] @ u, segs[:, 2:4] @ u]), axis=1)
    order = np.argsort(off)
    rows, cols = [], []
    # Only pairs within `distance` across can join: a sweep over the sorted offsets.
    for k in range(1, n):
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
        r, c = np.concatenate(rows), np.concatenate(cols)
    else:
        r = c = np.zeros(0, dtype=int)
    g = coo_matrix((np.ones(r.size), (r, c)), shape=(n, n))
    return connected_components(g, directed=False)[1]


def spatial_clusters(segments, labels, centres, distance, collinear_distance=None):
    """Wall-cluster label per segment (-1 for segments of dropped directions) and, per wall
    cluster, the id of its angular cluster. Without collinear_distance: the thesis rule."""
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
        comp = _components(segments[idx], alpha, distance, collinear)
        k = comp.max() + 1
        wall[idx] = comp + next_id
        wall_angle_id.extend([a_id] * k)
        next_id += k
    return wall, np.array(wall_angle_id, dtype=int)
