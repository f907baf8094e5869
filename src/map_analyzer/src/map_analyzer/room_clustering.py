"""Step 6 (thesis §4.3.1): rooms by DBSCAN over internal faces.

The distance between two adjacent internal faces is the wall-coverage weight of their common
edge, w(o, o') = (length of the edge covered by observed wall segments) / (edge length): a
well-covered edge means a wall separates them. Non-adjacent faces have no distance (a sparse
precomputed matrix, so DBSCAN only sees adjacencies and memory stays linear in the faces).
With min_samples = 1 every face is a core point, so a room is a set of faces linked by
edges with coverage at most eps: DBSCAN's clusters are then the connected components of that
graph, numbered in the order of their lowest face, which is what is computed here (SciPy's
connected components; scikit-learn's DBSCAN gave the same labels, test_dbscan_labels, at the
cost of its imports and input checks).
"""
import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components

_EPS0 = 1e-6  # explicit zero distances must stay stored entries of the sparse matrix


def face_pair_coverage(arr, allowed):
    """Aggregate edges per adjacent face pair among `allowed` faces.

    Returns (i, j, coverage) with i < j, coverage = covered length / shared length.
    """
    fa, fb, e = arr.neighbours()
    keep = allowed[fa] & allowed[fb]
    fa, fb, e = fa[keep], fb[keep], e[keep]
    i, j = np.minimum(fa, fb), np.maximum(fa, fb)
    if i.size == 0:
        return i, j, np.zeros(0)
    key = i * arr.n_faces + j
    uniq, inv = np.unique(key, return_inverse=True)
    length = np.bincount(inv, arr.edge_length[e])
    cov = np.bincount(inv, arr.edge_covered[e])
    return uniq // arr.n_faces, uniq % arr.n_faces, np.where(length > 0, cov / np.maximum(length, 1e-12), 0.0)


def cluster_rooms(arr, internal, eps):
    """Return a list of face-id arrays, one per room (internal faces only)."""
    idx = np.flatnonzero(internal)
    if idx.size == 0:
        return []
    i, j, w = face_pair_coverage(arr, internal)
    if i.size == 0:
        # No two internal faces are adjacent (one internal face, or internal faces kept apart
        # by external ones, e.g. two rooms seen with an unknown gap between them, early in an
        # exploration): the graph of §4.3.1 has no edge and every face is a room of its own,
        # which is what DBSCAN with min_samples = 1 returns. scikit-learn's sparse
        # precomputed path fails on a graph without entries, so it is not called.
        return [idx[k:k + 1] for k in range(idx.size)]
    pos = np.full(arr.n_faces, -1)
    pos[idx] = np.arange(idx.size)
    n = idx.size
    labels = dbscan_labels(pos[i], pos[j], w, n, eps)
    return [idx[labels == k] for k in range(labels.max() + 1)]


def dbscan_labels(a, b, dist, n, eps):
    """DBSCAN(eps, min_samples=1, metric="precomputed") labels of `n` points whose only finite
    distances are `dist` between the pairs (a, b): the components of the pairs within eps (the
    +_EPS0 keeps a zero distance a stored entry, as the sparse matrix given to scikit-learn had)."""
    near = dist + _EPS0 <= eps + _EPS0
    g = csr_matrix((np.ones(int(near.sum())), (a[near], b[near])), shape=(n, n))
    _, labels = connected_components(g, directed=False)
    return labels
