"""Vectorised replacements of Python loops compute exactly what the loops did."""
import numpy as np
import pytest

from map_analyzer.representative_lines import _group_medians


@pytest.mark.parametrize("seed", range(6))
def test_group_medians_are_numpys(seed):
    rng = np.random.default_rng(seed)
    sizes = rng.integers(0, 9, 40)
    values = np.round(rng.uniform(0, 0.5, sizes.sum()), 2)  # ties, as extents in half cells have
    bounds = np.cumsum(sizes)[:-1]
    ref = np.array([np.median(x) if x.size else 0.0 for x in np.split(values, bounds)])
    assert np.array_equal(_group_medians(values, sizes), ref)


def test_prediction_score_with_the_rooms_hull_is_the_full_score():
    """best_extension scores room + extension with the room's hull points instead of all of its
    faces' vertices: the same Phi, bit for bit, on the faces of a furnished partial office."""
    from conftest import RES, frontiers_of, unknown_box
    from map_analyzer import GridMap, LayoutParams, predict_layout
    from map_analyzer import synthetic_maps as sm
    from map_analyzer.face_graph import FaceGraph
    from map_analyzer.geometric_prediction import RoomScorer
    data, _, _ = sm.render(sm.grid_office(3, 2), RES, 17.0)
    h, w = data.shape
    seen = unknown_box(data, 0.6 * w * RES, 0, w * RES, h * RES)
    res = predict_layout(GridMap(seen, RES), frontiers_of(seen))
    arr = res.arrangement
    scorer = RoomScorer(arr, LayoutParams())
    graph = FaceGraph(arr)
    rng = np.random.default_rng(3)
    checked = 0
    for room in res.rooms:
        base = frozenset(room.observed_faces)
        hull = scorer.hull_points(base)
        near = sorted({g for f in base for g in graph.neighbours(f)} - base)
        for _ in range(10):
            if not near:
                break
            ext = frozenset(rng.choice(near, size=min(len(near), int(rng.integers(1, 4))), replace=False).tolist())
            assert scorer.score(base | ext, ext, hull) == scorer.score(base | ext)
            checked += 1
    assert checked >= 20
