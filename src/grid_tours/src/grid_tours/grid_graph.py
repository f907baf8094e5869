"""Shortest paths on the robot-inflated ground-truth grid (the oracle tour, evaluate_slam's coverage drive).

Cells closer than the robot radius to an obstacle are blocked (the planner's lethal zone);
moves are 8-connected without cutting corners. A move costs its length times the mean of its two
cells' costs (1 by default: plain lengths in metres; evaluate_slam makes cells near walls dearer so
its paths keep to the middle of doors). Lengths from one source to every cell come from Dijkstra
(scipy.sparse.csgraph): the same optimal lengths an A* search returns for each pair, in one search
per source instead of one per pair.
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
    """The reachable cells as a weighted graph, for repeated shortest-path queries. Cells are (row, col)."""

    def __init__(self, reachable, resolution, cell_cost=None):
        self.shape = reachable.shape
        self.index = -np.ones(reachable.shape, dtype=np.int64)
        cells = np.argwhere(reachable)
        self.cells = cells
        self.index[cells[:, 0], cells[:, 1]] = np.arange(len(cells))
        cost = np.ones(reachable.shape) if cell_cost is None else np.asarray(cell_cost, dtype=float)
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
            length = resolution * (np.sqrt(2.0) if dr and dc else 1.0)
            weights.append(length * 0.5 * (cost[rr, cc] + cost[rr + dr, cc + dc]))
        n = len(cells)
        s, t, w = np.concatenate(sources), np.concatenate(targets), np.concatenate(weights)
        self.matrix = coo_matrix((np.concatenate([w, w]), (np.concatenate([s, t]), np.concatenate([t, s]))),
                                 shape=(n, n)).tocsr()

    def node(self, cell):
        node = self.index[cell[0], cell[1]]
        if node < 0:
            raise ValueError("cell %s is not reachable" % (cell,))
        return int(node)

    def nearest_node(self, cell):
        """The node of `cell`, or of the reachable cell nearest to it (e.g. a start rounded onto a wall)."""
        r, c = cell
        if 0 <= r < self.shape[0] and 0 <= c < self.shape[1] and self.index[r, c] >= 0:
            return int(self.index[r, c])
        return int(np.argmin((self.cells[:, 0] - r) ** 2 + (self.cells[:, 1] - c) ** 2))

    def cell(self, node):
        return int(self.cells[node, 0]), int(self.cells[node, 1])

    def pairwise(self, cells):
        """Matrix of shortest path lengths [m] between the given cells (inf when disconnected)."""
        nodes = [self.node(cell) for cell in cells]
        distances = dijkstra(self.matrix, directed=False, indices=nodes)
        return distances[:, nodes]

    def from_node(self, source):
        """(cost to every node, predecessor of every node) from one source node; inf / -9999 when unreachable."""
        return dijkstra(self.matrix, directed=False, indices=source, return_predecessors=True)

    @staticmethod
    def path(predecessors, source, target):
        """Nodes from source to target along `from_node(source)`'s predecessors."""
        nodes = [target]
        while nodes[-1] != source and predecessors[nodes[-1]] >= 0:
            nodes.append(int(predecessors[nodes[-1]]))
        return nodes[::-1]
