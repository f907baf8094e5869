"""Step 8 (thesis §4.3.4): geometric prediction of the whole layout of partial rooms.

Candidates O^_i: faces outside every room reached from the room within `prediction_steps`
adjacency steps without crossing an observed wall (an edge whose wall coverage exceeds the
DBSCAN eps), which drops the faces behind an observed wall of the room.

Score (Eq. 4.5-4.9): Phi = kU * Upsilon - kP * Psi - kO * Omega of the room plus a subset,
  Upsilon = sum over the boundary's representative lines of (covered length / boundary length
            on that line) (Eq. 4.7, with the union of the line's segments so the two faces of
            one wall are not counted twice),
  Psi     = (hull area - area) / area (Eq. 4.8),
  Omega   = number of distinct lines on the boundary (Eq. 4.9).
The thesis scores every subset of O^_i, which is exponential (2^|O^_i|). Here the search is a
beam search over connected extensions: start from the empty extension, grow every kept subset
by one candidate adjacent to it, keep the `prediction_beam_width` best, for at most
`prediction_max_added_faces` steps, over at most `prediction_max_candidates` candidates
(nearest first). It scores at most beam * candidates * steps subsets per room (6*40*12 =
2880 by default), always includes the empty extension (no prediction when nothing beats the
observed room), and returns the best subset seen.
"""
import cv2
import numpy as np
import shapely


class RoomScorer:
    def __init__(self, arr, params):
        self.arr = arr
        self.p = params
        self.n_lines = int(arr.edge_line.max()) + 2 if len(arr.edge_line) else 1
        self.n_edges = len(arr.edge_length)
        # One vectorised shapely call instead of a .coords per face (which cost ~0.3 ms each on
        # the hundreds of faces of a large map); the same vertices, without each ring's closing point.
        rings = shapely.get_exterior_ring(np.asarray(arr.polygons, dtype=object))
        xy, owner = shapely.get_coordinates(rings, return_index=True)
        bounds = np.searchsorted(owner, np.arange(len(arr.polygons) + 1))
        self.vertices = [xy[a:max(a, b - 1)].astype(np.float32) for a, b in zip(bounds[:-1], bounds[1:])]

    def hull_points(self, faces):
        """Vertices of the convex hull of `faces` (float32): the hull of a room plus an
        extension is the hull of these plus the extension's vertices, so the beam search
        (best_extension) passes them instead of every vertex of the room's faces."""
        if not faces:
            return np.zeros((0, 2), np.float32)
        return cv2.convexHull(np.concatenate([self.vertices[f] for f in faces])).reshape(-1, 2)

    def score(self, faces, hull_of=None, base_hull=None):
        """Phi of the face set `faces`; with `base_hull` (hull_points of a subset of it), the
        convex hull (Psi) is taken over those points and the vertices of `hull_of`, the rest."""
        arr = self.arr
        faces = np.fromiter(faces, dtype=int)
        edges = np.concatenate([arr.face_edges[f] for f in faces])
        cnt = np.bincount(edges, minlength=self.n_edges)
        b = edges[cnt[edges] == 1]  # boundary edges: used by exactly one face of the set
        line = arr.edge_line[b] + 1  # 0 = extent border
        length = np.bincount(line, arr.edge_length[b], minlength=self.n_lines)
        cov = np.bincount(line, arr.edge_covered[b], minlength=self.n_lines)
        present = length > 1e-9
        upsilon = float(np.sum(cov[1:][present[1:]] / length[1:][present[1:]]))
        omega = int(np.count_nonzero(present))
        area = float(arr.areas[faces].sum())
        if base_hull is None:
            hull = cv2.convexHull(np.concatenate([self.vertices[f] for f in faces]))
        else:
            hull = cv2.convexHull(np.concatenate([base_hull] + [self.vertices[f] for f in hull_of]))
        psi = max(0.0, (float(cv2.contourArea(hull)) - area) / max(area, 1e-12))
        return self.p.k_upsilon * upsilon - self.p.k_psi * psi - self.p.k_omega * omega


def candidate_faces(room_faces, owned, graph, params):
    """Faces outside every room within `prediction_steps` open steps, nearest first."""
    eps = params.room_dbscan_eps
    seen = set(room_faces)
    layer = list(room_faces)
    out = []
    for _ in range(params.prediction_steps):
        nxt = []
        for f in layer:
            for g in graph.open_neighbours(f, eps):
                if g not in seen and g not in owned:
                    seen.add(g)
                    nxt.append(g)
                    out.append(g)
        layer = nxt
    return out[:params.prediction_max_candidates]


def best_extension(room_faces, candidates, graph, scorer, params):
    """Beam search for the subset of candidates maximising Phi; returns (set, score, evaluated)."""
    base = frozenset(room_faces)
    cand = set(candidates)
    eps = params.room_dbscan_eps
    best_set, best_score = frozenset(), scorer.score(base)
    base_hull = scorer.hull_points(base)
    beam = [(best_score, frozenset())]
    evaluated = 1
    for _ in range(min(params.prediction_max_added_faces, len(cand))):
        nxt = {}
        for _, ext in beam:
            grown = base | ext
            reach = {g for f in grown for g in graph.open_neighbours(f, eps) if g in cand and g not in ext}
            for g in reach:
                s = ext | {g}
                if s not in nxt:
                    nxt[s] = scorer.score(base | s, s, base_hull)
                    evaluated += 1
        if not nxt:
            break
        beam = sorted(((v, s) for s, v in nxt.items()), key=lambda t: -t[0])[:params.prediction_beam_width]
        if beam[0][0] > best_score + 1e-9:
            best_score, best_set = beam[0]
    return set(best_set), best_score, evaluated


def predict_rooms(rooms, arr, graph, params):
    """Extend every partial room in place (§4.3.4). Returns the number of subsets scored."""
    scorer = RoomScorer(arr, params)
    owned = set()
    for r in rooms:
        owned |= r.faces
    total = 0
    for r in rooms:
        r.observed_faces = set(r.faces)
        if not r.partial:
            continue
        cands = candidate_faces(r.faces, owned, graph, params)
        if not cands:
            continue
        ext, _, n = best_extension(r.faces, cands, graph, scorer, params)
        total += n
        if ext:
            r.faces |= ext
            r.predicted = True
            owned |= ext
    return total
