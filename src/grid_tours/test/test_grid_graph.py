"""Shortest paths on reachable grids (grid_tours.grid_graph), hand-checked."""
import math

import numpy as np
import pytest

from grid_tours.grid_graph import GridGraph, UnreachableStart, reachable_from, traversable_cells


def walled(rows, cols):
    """Free interior with a one-cell wall all around."""
    free = np.zeros((rows, cols), dtype=bool)
    free[1:-1, 1:-1] = True
    return free


def test_grid_paths_do_not_cut_corners():
    reachable = np.ones((3, 4), dtype=bool)
    assert GridGraph(reachable, 1.0).pairwise([(0, 0), (2, 3)])[0, 1] == pytest.approx(1 + 2 * math.sqrt(2))
    reachable[1, 1] = False
    assert GridGraph(reachable, 1.0).pairwise([(0, 0), (2, 2)])[0, 1] == pytest.approx(4.0)


def test_start_inside_a_wall_is_a_clear_error():
    free = walled(30, 30)
    free[5:25, 5:25] = False
    with pytest.raises(UnreachableStart):
        reachable_from(free, (15, 15), snap_cells=3)


def test_cell_costs_weigh_each_move_by_the_mean_of_its_two_cells():
    reachable = np.ones((1, 3), dtype=bool)
    cost = np.array([[1.0, 3.0, 5.0]])
    d = GridGraph(reachable, 0.5, cell_cost=cost).pairwise([(0, 0), (0, 2)])
    assert d[0, 1] == pytest.approx(0.5 * 2.0 + 0.5 * 4.0)


def test_dear_cells_near_walls_send_the_path_around_them():
    # A 3 x 5 free block: the straight middle row costs 10 per cell, the top row 1; the cheapest path from
    # the left to the right end of the middle row leaves it at once and comes back at the end.
    reachable = np.ones((3, 5), dtype=bool)
    cost = np.ones((3, 5))
    cost[1, 1:4] = 10.0
    cost[0, :] = 1.0
    graph = GridGraph(reachable, 1.0, cell_cost=cost)
    source, target = graph.node((1, 0)), graph.node((1, 4))
    dist, pred = graph.from_node(source)
    cells = [graph.cell(n) for n in GridGraph.path(pred, source, target)]
    assert cells[0] == (1, 0) and cells[-1] == (1, 4)
    assert all(c[0] != 1 for c in cells[1:-1])          # never through the dear middle
    assert dist[target] == pytest.approx(2 * math.sqrt(2) + 2.0)


def test_nearest_node_snaps_off_grid_and_blocked_cells():
    reachable = np.zeros((4, 4), dtype=bool)
    reachable[2:, 2:] = True
    graph = GridGraph(reachable, 1.0)
    assert graph.cell(graph.nearest_node((3, 3))) == (3, 3)
    assert graph.cell(graph.nearest_node((0, 0))) == (2, 2)
    assert graph.cell(graph.nearest_node((-5, 9))) == (2, 3)
    with pytest.raises(ValueError):
        graph.node((0, 0))


def test_traversable_cells_keep_the_robot_radius_from_walls():
    free = walled(9, 9)
    t = traversable_cells(free, 0.1, 0.25)
    # 0.1 m cells: a cell centre is 0.1 m per cell from the wall cell centres; > 0.25 m needs 3 cells.
    assert t[4, 4] and t[3, 3] and not t[2, 4] and not t[1, 1]
    reach, start = reachable_from(t, (4, 4))
    assert start == (4, 4) and reach.sum() == t.sum()
