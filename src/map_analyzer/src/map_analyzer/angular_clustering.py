"""Step 3 (thesis §4.3.1): angular clustering of segments with MeanShift.

A wall direction is an angle modulo 180 deg, so 0 and 179 deg are the same wall direction.
Each direction theta is mapped to the point (cos 2theta, sin 2theta) on the unit circle, where
the wrap-around disappears, and MeanShift runs there. A bandwidth of b degrees becomes the
chord 2 sin(b) between doubled angles 2b apart.
"""
import math

import numpy as np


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
        labels = mean_shift(pts, seeds, bw)
        labels = np.unique(labels, return_inverse=True)[1]
    k = labels.max() + 1
    sx = np.bincount(labels, weights * pts[:, 0], minlength=k)
    sy = np.bincount(labels, weights * pts[:, 1], minlength=k)
    centres = np.mod(0.5 * np.arctan2(sy, sx), math.pi)
    return labels, centres


def mean_shift(points, seeds, bandwidth, max_iter=300):
    """Labels of scikit-learn's MeanShift(bandwidth, seeds, cluster_all=True).fit_predict, the
    same algorithm step for step (flat kernel: each seed climbs to the mean of the points
    within `bandwidth` until it moves less than 1e-3 bandwidth; converged means closer than
    `bandwidth` to a denser one are dropped; every point takes its nearest mean), on the few
    hundred 2-D points and dozen seeds of one map in NumPy: scikit-learn's ball trees, input
    validation and joblib dispatch cost ~150 ms per call here (profiled on the laser tours, doc/measurements/2026-12-18-layout-latency.md) and 1.4 s of
    imports at start-up. Ties and the order of summation may differ in the last bits only
    (test_angular_mean_shift_matches_scikit_learn)."""
    points = np.asarray(points, dtype=float)
    stop = 1e-3 * bandwidth
    found = {}
    for seed in np.asarray(seeds, dtype=float):
        mean = seed
        it = 0
        n = 0
        while True:
            within = points[np.sqrt(((points - mean) ** 2).sum(axis=1)) <= bandwidth]
            n = len(within)
            if n == 0:
                break
            old = mean
            mean = within.mean(axis=0)
            if np.linalg.norm(mean - old) < stop or it == max_iter:
                break
            it += 1
        if n:
            found[tuple(mean)] = n
    if not found:
        raise ValueError("no point within the bandwidth of a seed")
    ranked = sorted(found.items(), key=lambda kv: (kv[1], kv[0]), reverse=True)
    centres = np.array([c for c, _ in ranked])
    unique = np.ones(len(centres), dtype=bool)
    for i in range(len(centres)):
        if unique[i]:
            unique[np.sqrt(((centres - centres[i]) ** 2).sum(axis=1)) <= bandwidth] = False
            unique[i] = True
    centres = centres[unique]
    d = ((points[:, None, :] - centres[None, :, :]) ** 2).sum(axis=2)
    return np.argmin(d, axis=1)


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
