"""Oracle bound on small synthetic grids with hand-checked answers: ray casting, set cover, the bound itself
(its shortest paths and tour: grid_tours' tests)."""
import math

import numpy as np
import pytest

from grid_tours.ground_truth_grid import GroundTruthGrid
from exploration_experiments.oracle.oracle_bound import compute_oracle
from exploration_experiments.oracle.viewpoint_set_cover import greedy_cover
from exploration_experiments.oracle.viewpoint_visibility import VisibilityCaster


def walled(rows, cols):
    """Free interior with a one-cell wall all around."""
    free = np.zeros((rows, cols), dtype=bool)
    free[1:-1, 1:-1] = True
    return free


def test_ray_casting_stops_at_walls_and_at_range():
    free = walled(21, 41)
    free[:, 20] = False                       # a full wall splits the room
    caster = VisibilityCaster(free, range_cells=10)
    seen = set(caster.visible(10, 10).tolist())
    cells = {(i // 41, i % 41) for i in seen}
    assert all(free[r, c] for r, c in cells)
    assert all(c < 20 for _, c in cells), "a ray went through the wall"
    assert all(math.hypot(r - 10, c - 10) <= 10.8 for r, c in cells), "a ray went beyond its range"
    assert (10, 19) in cells and (10, 1) in cells and (1, 10) in cells   # within 10 cells, in line of sight
    assert (10, 0) not in cells


def test_ray_casting_sees_a_whole_convex_room():
    free = walled(12, 12)
    caster = VisibilityCaster(free, range_cells=30)
    assert len(caster.visible(5, 5)) == free.sum()


def test_greedy_cover_picks_the_hand_computed_sets():
    sets = [np.array([0, 1, 2]), np.array([2, 3]), np.array([3, 4]), np.array([4])]
    picked, covered = greedy_cover(sets, 5)
    assert picked == [0, 2] and covered.all()
    picked, covered = greedy_cover(sets, 5, initially_covered=np.array([3, 4]))
    assert picked == [0]


def test_oracle_in_a_single_room_is_the_start_alone():
    grid = GroundTruthGrid(walled(50, 50), 0.1, (0.0, 0.0), (2.5, 2.5, 0.0), 10.0)
    oracle = compute_oracle(grid)
    assert oracle["viewpoints"] == 1 and oracle["length_m"] == 0.0 and oracle["seen_pct"] == 100.0


def test_oracle_in_a_long_corridor_drives_until_the_far_end_is_in_range():
    # 1 m x 30 m corridor (0.1 m cells), laser range 10 m, start at the west end: the last cell
    # (x = 29.95) is seen only from x >= 19.95 -> the tour is about 19.5 m (19.45 ... 20 m).
    free = np.zeros((12, 302), dtype=bool)
    free[1:11, 1:301] = True
    grid = GroundTruthGrid(free, 0.1, (-0.1, -0.1), (0.45, 0.45, 0.0), 10.0)
    oracle = compute_oracle(grid)
    assert oracle["seen_pct"] == 100.0 and oracle["unseeable_cells"] == 0
    assert 19.4 <= oracle["length_m"] <= 20.1
    assert oracle["time_s"] == pytest.approx(oracle["length_m"] / 0.5)
    assert oracle["tour"][0] == pytest.approx([0.45, 0.45], abs=0.11)


def test_oracle_sees_every_free_cell_of_rooms_behind_doors():
    # Two 4 x 4 m rooms joined by a 1 m door in a wall; the far room's corners are hidden from the first.
    free = walled(82, 42)
    free[41, :] = False
    free[41, 16:26] = True
    grid = GroundTruthGrid(free, 0.1, (0.0, 0.0), (2.0, 2.0, 0.0), 10.0)
    oracle = compute_oracle(grid)
    assert oracle["target_cells"] == int(free.sum())
    assert oracle["seen_pct"] == 100.0 and oracle["viewpoints"] >= 2
    # At least as far as the door line (y = 4.1 m) minus the ~2 m from which the hidden corners show.
    assert oracle["length_m"] > 1.0
