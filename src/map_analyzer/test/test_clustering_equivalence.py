"""The NumPy MeanShift and the components-based DBSCAN give scikit-learn's labels (both
replaced scikit-learn calls whose overhead dominated the steps on real maps)."""
import math

import numpy as np
import pytest
from scipy.sparse import csr_matrix

from map_analyzer.angular_clustering import _histogram_peaks, mean_shift
from map_analyzer.room_clustering import _EPS0, dbscan_labels


@pytest.mark.parametrize("seed", range(12))
def test_angular_mean_shift_matches_scikit_learn(seed):
    from sklearn.cluster import MeanShift
    rng = np.random.default_rng(seed)
    # A building's directions: a dominant one, its perpendicular, an oblique one, clutter.
    base = rng.uniform(0, math.pi)
    ang = np.concatenate([base + rng.normal(0, 0.01, rng.integers(20, 300)),
                          base + math.pi / 2 + rng.normal(0, 0.02, rng.integers(5, 200)),
                          base + rng.uniform(0.3, 1.2) + rng.normal(0, 0.01, rng.integers(0, 20)),
                          rng.uniform(0, math.pi, rng.integers(0, 40))])
    w = rng.uniform(0.1, 5.0, ang.size) ** 2
    pts = np.column_stack([np.cos(2 * ang), np.sin(2 * ang)])
    bw = 2.0 * math.sin(math.radians(8.0))
    seeds = _histogram_peaks(ang, w, 8.0)
    ref = MeanShift(bandwidth=bw, seeds=seeds, cluster_all=True).fit_predict(pts)
    assert np.array_equal(mean_shift(pts, seeds, bw), ref)


@pytest.mark.parametrize("seed", range(12))
def test_dbscan_labels_match_scikit_learn(seed):
    from sklearn.cluster import DBSCAN
    from sklearn.neighbors import sort_graph_by_row_values
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 300))
    m = int(rng.integers(1, 3 * n))
    a, b = rng.integers(0, n, m), rng.integers(0, n, m)
    keep = a < b
    a, b = a[keep], b[keep]
    key, first = np.unique(a * n + b, return_index=True)
    a, b = a[first], b[first]
    # Coverages as the faces give them: many exactly 0 (open edges) or 1 (walls).
    d = np.where(rng.random(a.size) < 0.3, 0.0, np.where(rng.random(a.size) < 0.5, 1.0, rng.random(a.size)))
    if a.size == 0:
        return
    eps = 0.3
    data = np.concatenate([d, d]) + _EPS0
    g = sort_graph_by_row_values(csr_matrix((data, (np.concatenate([a, b]), np.concatenate([b, a]))), shape=(n, n)),
                                 warn_when_not_sorted=False)  # as the pipeline passed it before
    ref = DBSCAN(eps=eps + _EPS0, min_samples=1, metric="precomputed").fit_predict(g)
    assert np.array_equal(dbscan_labels(a, b, d, n, eps), ref)
