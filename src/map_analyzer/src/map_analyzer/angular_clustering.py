"""Step 3 (thesis §4.3.1): angular clustering of segments with MeanShift.

A wall direction is an angle modulo 180 deg, so 0 and 179 deg are the same wall direction.
Each direction theta is mapped to the point (cos 2theta, sin 2theta) on the unit circle, where
the wrap-around disappears, and MeanShift runs there. A bandwidth of b degrees becomes the
chord 2 sin(b) between doubled angles 2b apart.
"""
import math

import numpy as np
from sklearn.cluster import MeanShift


def segment_directions(segments):
    """Direction of each segment in [0, pi)."""
    d = segments[:, 2:4] - segments[:, 0:2]
    return np.mod(np.arctan2(d[:, 1], d[:, 0]), math.pi)


def cluster_directions(angles, bandwidth_deg, weights=None):
    """Cluster angles (radians, any range, modulo pi).

    Returns (labels (N,), cluster angles (K,) in [0, pi)); each cluster angle is the
    length-weighted circular mean of its members' doubled angles, halved.
    """
    angles = np.asarray(angles, dtype=float)
    if angles.size == 0:
        return np.zeros(0, dtype=int), np.zeros(0)
    weights = np.ones_like(angles) if weights is None else np.asarray(weights, dtype=float)
    pts = np.column_stack([np.cos(2 * angles), np.sin(2 * angles)])
    if angles.size == 1:
        labels = np.zeros(1, dtype=int)
    else:
        bw = 2.0 * math.sin(math.radians(min(bandwidth_deg, 45.0)))
        # Bin seeding starts one mean-shift climb per occupied bandwidth-sized bin instead of
        # one per segment: the same modes, a hundred times fewer climbs on large maps.
        labels = MeanShift(bandwidth=bw, bin_seeding=True, cluster_all=True).fit_predict(pts)
    k = labels.max() + 1
    sx = np.bincount(labels, weights * pts[:, 0], minlength=k)
    sy = np.bincount(labels, weights * pts[:, 1], minlength=k)
    centres = np.mod(0.5 * np.arctan2(sy, sx), math.pi)
    return labels, centres


def drop_minor_directions(labels, weights, min_fraction):
    """Mark (-1) the segments of directions carrying less than `min_fraction` of all wall length.

    Corners and clutter leave a few short segments at odd angles; as representative lines they
    would cut every room they cross. A real oblique wall carries enough length to stay.
    """
    if labels.size == 0:
        return labels
    per = np.bincount(labels, weights)
    weak = per < min_fraction * per.sum()
    out = labels.copy()
    out[weak[labels]] = -1
    return out
