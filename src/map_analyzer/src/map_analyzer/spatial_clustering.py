"""Step 4 (thesis §4.3.1): spatial clustering inside each angular cluster.

Segments of one angular cluster (direction alpha) are represented by the offset of the
line of direction alpha through their midpoint; two segments whose lines are closer than
the threshold (0.9 m) are in the same wall cluster. Chaining these pairs (single linkage,
as the pairwise rule implies) is a sort and a split at every gap larger than the threshold.
"""
import numpy as np


def line_normal(alpha):
    return np.array([-np.sin(alpha), np.cos(alpha)])


def spatial_clusters(segments, labels, centres, distance):
    """Return wall-cluster label per segment (-1 never occurs) and, per wall cluster, its angular id."""
    n = len(segments)
    wall = np.full(n, -1, dtype=int)
    wall_angle_id = []
    mids = 0.5 * (segments[:, 0:2] + segments[:, 2:4])
    next_id = 0
    for a_id, alpha in enumerate(centres):
        idx = np.flatnonzero(labels == a_id)
        if idx.size == 0:
            continue
        off = mids[idx] @ line_normal(alpha)
        order = np.argsort(off)
        breaks = np.flatnonzero(np.diff(off[order]) > distance)
        groups = np.split(order, breaks + 1)
        for g in groups:
            wall[idx[g]] = next_id
            wall_angle_id.append(a_id)
            next_id += 1
    return wall, np.array(wall_angle_id, dtype=int)
