"""The ground-truth grid from the simulator's served convention (grid_tours.ground_truth_grid); the file
readers are tested with the worlds in exploration_experiments/test/test_worlds.py."""
import numpy as np
import pytest

from grid_tours.ground_truth_grid import GroundTruthGrid


def test_served_grid_keeps_reachable_as_free_and_walls_apart_from_unreachable_space():
    values = np.array([[0, 100, -1],
                       [0, 0, 100]])            # row 0 is the bottom row
    grid = GroundTruthGrid.from_served(values, 0.5, (-1.0, 2.0))
    assert grid.free.tolist() == [[True, False, False], [True, True, False]]
    assert grid.obstacle.tolist() == [[False, True, False], [False, False, True]]
    assert grid.free_area_m2 == pytest.approx(3 * 0.25)
    assert grid.cell(-0.9, 2.6) == (1, 0)          # (row, col), y up
    assert grid.point(1, 2) == pytest.approx((0.25, 2.75))
    assert grid.start is None
