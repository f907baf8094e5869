import numpy as np
import pytest

from world_generator.free_space import footprint_reachable, free_area_m2, reachable_mask


def corridor_with_gap(gap_px):
    """Two 2 m x 2 m rooms (0.05 m/px) joined through an opening of gap_px pixels."""
    free = np.zeros((40, 90), bool)
    free[0:40, 0:40] = True
    free[0:40, 50:90] = True
    top = 20 - gap_px // 2
    free[top:top + gap_px, 40:50] = True
    return free


def test_reachable_area_counts_only_the_start_component():
    free = corridor_with_gap(0)
    assert free_area_m2(free, (10, 10), 0.05) == pytest.approx(4.0)
    assert not reachable_mask(free, (10, 10))[10, 60]
    assert not reachable_mask(free, (0, 45)).any()  # a start in a wall reaches nothing


def test_robot_disc_needs_a_wide_enough_opening():
    narrow, wide = corridor_with_gap(6), corridor_with_gap(14)  # 0.3 m and 0.7 m
    assert reachable_mask(narrow, (20, 10))[20, 70]
    assert not footprint_reachable(narrow, (20, 20), 0.05, 0.2)[20, 70]
    assert footprint_reachable(wide, (20, 20), 0.05, 0.2)[20, 70]
