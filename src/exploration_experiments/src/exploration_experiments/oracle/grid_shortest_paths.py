"""Shortest path lengths on the robot-inflated ground-truth grid (for the oracle tour).

Cells closer than the robot radius to an obstacle are blocked (the planner's lethal zone);
moves are 8-connected without cutting corners. Lengths from one source to every cell come
from Dijkstra (scipy.sparse.csgraph): the same optimal lengths an A* search returns for each
pair, in one search per source instead of one per pair.
"""
import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra


class UnreachableStart(ValueError):
    pass


def traversable_cells(free, resolution, robot_radius):
    """Cells whose centre is farther than robot_radius from every non-free cell centre."""
    clearance = ndimage.distance_transform_edt(free) * resolution
    return clearance > robot_radius


def reachable_from(traversable, start_cell, snap_cells=5):
    """Mask of the 8-connected traversable component of the start (snapped to the nearest traversable
    cell within snap_cells when the start itself is too close to a wall)."""
    rows, cols = traversable.shape
    r0, c0 = start_cell
    best = None
    for radius in range(snap_cells + 1):
        for r in range(max(0, r0 - radius), min(rows, r0 + radius + 1)):
            for c in range(max(0, c0 - radius), min(cols, c0 + radius + 1)):
                if traversable[r, c]:
                    d = (r - r0) ** 2 + (c - c0) ** 2
                    if best is None or d < best[0]:
                        best = (d, r, c)
        if best is not None:
            break
    if best is None:
        raise UnreachableStart("the start cell %s is inside or against a wall (no traversable cell within %d)"
                               % (start_cell, snap_cells))
    labels, _ = ndimage.label(traversable, structure=np.ones((3, 3), int))
    return labels == labels[best[1], best[2]], (best[1], best[2])


class GridGraph:
    """The reachable cells as a weighted graph (metres), for repeated shortest-path queries."""

    def __init__(self, reachable, resolution):
        self.shape = reachable.shape
        self.index = -np.ones(reachable.shape, dtype=np.int64)
        cells = np.argwhere(reachable)
        self.index[cells[:, 0], cells[:, 1]] = np.arange(len(cells))
        sources, targets, weights = [], [], []
        rows, cols = reachable.shape
        for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
            r_a = np.arange(0, rows - dr)
            c_a = np.arange(max(0, -dc), cols - max(0, dc))
            ok = reachable[np.ix_(r_a, c_a)] & reachable[np.ix_(r_a + dr, c_a + dc)]
            if dr and dc:   # diagonal: both orthogonal neighbours must be free (no corner cutting)
                ok &= reachable[np.ix_(r_a + dr, c_a)] & reachable[np.ix_(r_a, c_a + dc)]
            rr, cc = np.nonzero(ok)
            rr, cc = r_a[rr], c_a[cc]
            sources.append(self.index[rr, cc])
            targets.append(self.index[rr + dr, cc + dc])
            weights.append(np.full(len(rr), resolution * (np.sqrt(2.0) if dr and dc else 1.0)))
        n = len(cells)
        s, t, w = np.concatenate(sources), np.concatenate(targets), np.concatenate(weights)
        self.matrix = coo_matrix((np.concatenate([w, w]), (np.concatenate([s, t]), np.concatenate([t, s]))),
                                 shape=(n, n)).tocsr()

    def node(self, cell):
        node = self.index[cell[0], cell[1]]
        if node < 0:
            raise ValueError("cell %s is not reachable" % (cell,))
        return int(node)

    def pairwise(self, cells):
        """Matrix of shortest path lengths [m] between the given cells (inf when disconnected)."""
        nodes = [self.node(cell) for cell in cells]
        distances = dijkstra(self.matrix, directed=False, indices=nodes)
        return distances[:, nodes]
