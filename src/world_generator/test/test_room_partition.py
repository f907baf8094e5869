import numpy as np
import pytest
from shapely.geometry import box
from shapely.ops import unary_union

from world_generator.room_partition import cut_piece, cut_positions, merge_small


@pytest.mark.parametrize("seed", range(5))
def test_cut_positions_spacing(seed):
    rng = np.random.default_rng(seed)
    cuts = cut_positions(0.0, 47.3, 3.0, 6.0, rng)
    gaps = np.diff(cuts)
    assert cuts[0] == 0.0 and cuts[-1] == 47.3
    assert gaps.min() >= 3.0 - 0.051 and gaps.max() <= 6.0 + 0.051


def test_cut_piece_tiles_the_row():
    piece = box(0, 0, 40, 6)
    rooms = cut_piece(piece, "x", 3.0, 6.0, np.random.default_rng(1))
    assert len(rooms) >= 7
    assert sum(r.area for r in rooms) == pytest.approx(piece.area, rel=1e-6)
    assert unary_union(rooms).area == pytest.approx(piece.area, rel=1e-6)  # no overlaps


def test_oblique_cuts_make_slanted_walls_and_still_tile():
    piece = box(0, 0, 60, 6)
    rooms = cut_piece(piece, "x", 4.0, 7.0, np.random.default_rng(2), oblique_prob=1.0)
    assert unary_union(rooms).area == pytest.approx(piece.area, rel=1e-6)
    assert sum(r.area for r in rooms) == pytest.approx(piece.area, rel=1e-6)
    slanted = [r for r in rooms if abs(r.area - r.envelope.area) > 0.5]
    assert slanted, "oblique_prob=1 must slant at least one wall"


def test_merge_small_absorbs_slivers():
    rooms = [box(0, 0, 5, 5), box(5, 0, 5.8, 5), box(5.8, 0, 11, 5)]
    merged = merge_small(rooms, min_area=7.0, min_width=2.0)
    assert len(merged) == 2
    assert sum(r.area for r in merged) == pytest.approx(55.0)
