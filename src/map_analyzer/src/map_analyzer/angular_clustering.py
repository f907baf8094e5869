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
    weighted circular mean of its members' doubled angles, halved. The pipeline weighs by
    squared length: a segment's angle error from its pixel-rounded endpoints falls as 1/length.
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
        # Seeds: the peaks of the weighted direction histogram, so MeanShift climbs from a
        # dozen starts instead of one per segment (or per bin); it still finds the modes.
        seeds = _histogram_peaks(angles, weights, bandwidth_deg)
        labels = MeanShift(bandwidth=bw, seeds=seeds, cluster_all=True).fit_predict(pts)
        labels = np.unique(labels, return_inverse=True)[1]
    k = labels.max() + 1
    sx = np.bincount(labels, weights * pts[:, 0], minlength=k)
    sy = np.bincount(labels, weights * pts[:, 1], minlength=k)
    centres = np.mod(0.5 * np.arctan2(sy, sx), math.pi)
    return labels, centres


def _histogram_peaks(angles, weights, bandwidth_deg, max_peaks=12):
    """Seeds on the doubled-angle circle at the local maxima of a 1-deg direction histogram."""
    deg = np.mod(np.degrees(angles), 180.0)
    hist = np.bincount(np.floor(deg).astype(int) % 180, weights, minlength=180)
    k = max(1, int(round(bandwidth_deg / 2)))
    kernel = np.ones(2 * k + 1)
    smooth = np.convolve(np.r_[hist[-k:], hist, hist[:k]], kernel, mode="valid")
    peak = (smooth >= np.roll(smooth, 1)) & (smooth > np.roll(smooth, -1)) & (smooth > 0)
    idx = np.flatnonzero(peak)
    idx = idx[np.argsort(-smooth[idx])][:max_peaks]
    a = np.radians(idx + 0.5)
    return np.column_stack([np.cos(2 * a), np.sin(2 * a)])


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


def select_directions(labels, centres, lengths, min_fraction, min_wall, bandwidth_deg):
    """The building's wall directions among the angular clusters: labels with -1 for the
    segments of the others (ignored from then on).

    A building has few wall directions: a dominant one, its perpendicular, and the odd oblique
    wall; furniture, clutter, curved walls and noise add directions made of short segments,
    and in a furnished room they can carry a few percent of all edge length (a share
    threshold alone kept them, and dropped env08's real 45-degree chamfers, 1 % of its walls).
    Kept: the direction with most wall length; its perpendicular (within the bandwidth) when
    it carries `min_fraction` of the length; any direction holding a straight wall of at
    least `min_wall` metres (furniture is shorter, a real oblique wall is not).
    """
    if labels.size == 0:
        return labels
    k = int(labels.max()) + 1
    per = np.bincount(labels, lengths, minlength=k)
    longest = np.zeros(k)
    np.maximum.at(longest, labels, lengths)
    top = int(np.argmax(per))
    d = np.abs(np.mod(centres[:k] - centres[top], math.pi) - math.pi / 2)   # 0 when perpendicular
    keep = longest >= min_wall
    keep |= (d <= math.radians(bandwidth_deg)) & (per >= min_fraction * per.sum())
    keep[top] = True
    out = labels.copy()
    out[~keep[labels]] = -1
    return out
