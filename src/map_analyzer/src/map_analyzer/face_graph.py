"""Adjacency between faces with the wall coverage of the shared edges (§4.3.1-4.3.4)."""
import numpy as np

from .room_clustering import face_pair_coverage


class FaceGraph:
    def __init__(self, arr):
        i, j, w = face_pair_coverage(arr, np.ones(arr.n_faces, dtype=bool))
        self.adj = [dict() for _ in range(arr.n_faces)]
        for a, b, c in zip(i.tolist(), j.tolist(), w.tolist()):
            self.adj[a][b] = c
            self.adj[b][a] = c

    def open_neighbours(self, face, eps):
        """Neighbours reached without crossing an observed wall (coverage at most eps)."""
        return [g for g, c in self.adj[face].items() if c <= eps]

    def neighbours(self, face):
        return self.adj[face].keys()
