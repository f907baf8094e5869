"""Open tours through waypoints (grid_tours.tour) on hand-checked distance matrices."""
import math

import numpy as np
import pytest

from grid_tours.tour import nearest_neighbour, path_length, short_tour, two_opt


def test_tour_heuristics_on_a_line():
    xs = [0.0, 1.0, -2.0, 3.5]
    d = [[abs(a - b) for b in xs] for a in xs]
    nn = nearest_neighbour(d)
    assert nn == [0, 1, 3, 2] and path_length(d, nn) == pytest.approx(9.0)   # 1 + 2.5 + 5.5
    # 2-opt cannot reach the optimum 0 -> -2 -> 1 -> 3.5 (7.5) from there: it is a local search.
    order, length = short_tour(d)
    assert order[0] == 0 and sorted(order) == [0, 1, 2, 3] and length == pytest.approx(9.0)


def test_two_opt_fixes_a_crossing_left_by_nearest_neighbour():
    points = np.array([[3.0, 1.0], [0.0, 0.0], [3.0, 4.0], [2.0, 3.0], [2.0, 4.0]])
    d = np.linalg.norm(points[:, None] - points[None], axis=2)
    nn = nearest_neighbour(d)
    assert nn == [0, 3, 4, 2, 1] and path_length(d, nn) == pytest.approx(math.sqrt(5) + 1 + 1 + 5)
    order, length = short_tour(d)
    assert order == [0, 2, 4, 3, 1]                 # the optimum (checked over all 24 orders)
    assert length == pytest.approx(3 + 1 + 1 + math.sqrt(13))


def test_two_opt_never_lengthens_and_keeps_the_start():
    rng = np.random.default_rng(4)
    points = rng.uniform(0, 10, size=(12, 2))
    d = np.linalg.norm(points[:, None] - points[None], axis=2)
    nn = nearest_neighbour(d, 0)
    better = two_opt(d, nn)
    assert better[0] == 0 and sorted(better) == list(range(12))
    assert path_length(d, better) <= path_length(d, nn) + 1e-9
