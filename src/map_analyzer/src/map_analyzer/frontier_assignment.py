"""Algorithm 5 (thesis §4.3.2): assign a frontier to a face.

For each face, count the frontier points of every frontier that fall inside it; the frontier
with most points is the face's candidate, kept when it has at least `threshold` points.
All faces are processed at once through the face raster (one lookup per frontier point).
"""
import numpy as np


class FrontierCounts:
    """Counts of frontier points per (face, frontier) pair."""

    def __init__(self, arr, frontier_cells):
        """frontier_cells: list of (rows, cols) integer arrays, one per frontier (index order)."""
        faces, fronts = [], []
        for k, (r, c) in enumerate(frontier_cells):
            lab = arr.labels[r, c]
            lab = lab[lab >= 0]
            faces.append(lab)
            fronts.append(np.full(lab.size, k))
        self.n_faces = arr.n_faces
        self.n_frontiers = len(frontier_cells)
        if faces:
            f = np.concatenate(faces)
            k = np.concatenate(fronts)
        else:
            f = k = np.zeros(0, dtype=int)
        key = f.astype(np.int64) * max(1, self.n_frontiers) + k
        uniq, cnt = np.unique(key, return_counts=True)
        self.pair_face = uniq // max(1, self.n_frontiers)
        self.pair_front = uniq % max(1, self.n_frontiers)
        self.pair_count = cnt

    def assign(self, threshold):
        """Per face: (frontier index or -1, its count) as Algorithm 5 returns."""
        front = np.full(self.n_faces, -1, dtype=int)
        count = np.zeros(self.n_faces, dtype=int)
        # Strictly-greater comparison in frontier order = first frontier wins ties.
        order = np.lexsort((self.pair_front, -self.pair_count, self.pair_face))
        pf, pk, pc = self.pair_face[order], self.pair_front[order], self.pair_count[order]
        first = np.ones(pf.size, dtype=bool)
        first[1:] = pf[1:] != pf[:-1]
        pf, pk, pc = pf[first], pk[first], pc[first]
        ok = pc >= threshold
        front[pf[ok]] = pk[ok]
        count[pf[ok]] = pc[ok]
        return front, count

    def totals_in(self, faces):
        """Frontier-point totals per frontier over a set of faces (array of counts, one per frontier)."""
        sel = np.isin(self.pair_face, np.asarray(list(faces), dtype=int))
        return np.bincount(self.pair_front[sel], self.pair_count[sel], minlength=self.n_frontiers)
