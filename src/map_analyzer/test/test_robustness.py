"""Any building orientation, gmapping-like noise, bounded prediction search, bad input."""
import time

import numpy as np
import pytest

from conftest import RES, frontiers_of
from map_analyzer import Frontier, GridMap, LayoutParams, MapError, predict_layout
from map_analyzer import synthetic_maps as sm
from map_analyzer.evaluation import evaluate
from map_analyzer.geometric_prediction import best_extension


def _office_scores(rotation, noise_seed=None):
    data, lab, _ = sm.render(sm.corridor_office(4), RES, rotation)
    if noise_seed is not None:
        data = sm.add_gmapping_noise(data, np.random.default_rng(noise_seed))
    res = predict_layout(GridMap(data, RES), [])
    return evaluate([r.polygon for r in res.rooms], lab, RES)


@pytest.mark.parametrize("rotation", [0.0, 15.0, 37.0, 45.0, 90.0, 143.0])
def test_office_at_any_orientation(rotation):
    ev = _office_scores(rotation)
    assert ev["precision"] >= 0.9 and ev["recall"] >= 0.9, ev
    assert ev["mean_iou"] > 0.85


@pytest.mark.parametrize("rotation,seed", [(0.0, 1), (37.0, 2), (10.0, 3)])
def test_noisy_gmapping_like_office(rotation, seed):
    ev = _office_scores(rotation, seed)
    assert ev["precision"] >= 0.9 and ev["recall"] >= 0.9, ev


@pytest.mark.parametrize("rotation", [0.0, 20.0, 37.0])
def test_furnished_office_has_only_the_building_directions(rotation):
    # Free-standing desks and cupboards at random angles: no wall direction, no wall.
    data, lab, _ = sm.render(sm.corridor_office(4), RES, rotation)
    for seed in range(4):
        furnished = sm.add_furniture(data, lab, np.random.default_rng(seed), 20, RES)
        assert (furnished == 100).sum() > (data == 100).sum() + 200    # the boxes are there
        res = predict_layout(GridMap(furnished, RES), [])
        dirs = np.degrees([ln.alpha for ln in res.lines])
        off = np.minimum.reduce([np.abs((dirs - a + 90) % 180 - 90) for a in (rotation, rotation + 90)])
        assert off.max() < 1.0, sorted(set(np.round(dirs, 1)))
        ev = evaluate([r.polygon for r in res.rooms], lab, RES)
        assert ev["precision"] >= 0.9 and ev["recall"] >= 0.9, (seed, ev["precision"], ev["recall"])


def test_origin_pose_is_applied_to_outputs_and_frontiers(two_rooms):
    data, _, rooms = two_rooms
    g0 = GridMap(data, RES)
    g1 = GridMap(data, RES, (10.0, -5.0, np.pi / 2))
    r0 = predict_layout(g0, [])
    r1 = predict_layout(g1, [])
    a0 = sorted(r.polygon.area for r in r0.rooms)
    a1 = sorted(r.polygon.area for r in r1.rooms)
    assert np.allclose(a0, a1)
    # A map-frame frontier point is found in the grid through the origin pose.
    p = g1.to_map([[1.55, 1.55]])
    assert np.allclose(g1.from_map(p), [[1.55, 1.55]])


def test_prediction_search_is_bounded():
    # A large partially explored office: the beam search never scores more than its bound.
    data, lab, _ = sm.render(sm.grid_office(4, 2), RES, 20.0)
    rr, cc = np.nonzero(lab == 1)
    part = sm.explore_mask(data, (rr[len(rr) // 2], cc[len(rr) // 2]), 0.4)
    p = LayoutParams()
    t = time.perf_counter()
    res = predict_layout(GridMap(part, RES), frontiers_of(part), p)
    assert time.perf_counter() - t < 10.0
    bound = p.prediction_beam_width * p.prediction_max_candidates * p.prediction_max_added_faces + 1
    from map_analyzer.face_graph import FaceGraph
    from map_analyzer.geometric_prediction import RoomScorer, candidate_faces
    graph = FaceGraph(res.arrangement)
    scorer = RoomScorer(res.arrangement, p)
    owned = set().union(*[r.faces for r in res.rooms])
    for r in res.rooms:
        if r.partial:
            cands = candidate_faces(r.observed_faces, owned - r.faces, graph, p)
            assert len(cands) <= p.prediction_max_candidates
            _, _, n = best_extension(r.observed_faces, cands, graph, scorer, p)
            assert n <= bound


@pytest.mark.parametrize("make,words", [
    (lambda: GridMap(np.zeros((1, 5), np.int8), RES), "2x2"),
    (lambda: GridMap(np.zeros((5, 5), np.int8), 0.0), "resolution"),
    (lambda: GridMap(np.zeros((5, 5), np.int8), float("nan")), "resolution"),
    (lambda: GridMap(np.zeros((5, 5), np.int8), RES, (0, float("inf"), 0)), "origin"),
    (lambda: GridMap(np.full((5, 5), 120), RES), "-1..100"),
    (lambda: GridMap.from_msg_fields(5, 5, RES, [0] * 24, (0, 0, 0)), "width*height"),
    (lambda: GridMap.from_msg_fields(0, 0, RES, [], (0, 0, 0)), "empty map"),
])
def test_bad_maps_raise_a_clear_error(make, words):
    with pytest.raises(MapError, match=words.replace("*", r"\*").replace(".", r"\.")):
        make()


def test_bad_frontiers_and_unknown_only_map(two_rooms):
    data, _, _ = two_rooms
    g = GridMap(data, RES)
    with pytest.raises(MapError, match="non-finite"):
        predict_layout(g, [Frontier(1, np.array([[np.nan, 1.0]]))])
    with pytest.raises(MapError, match="outside the map"):
        predict_layout(g, [Frontier(1, np.array([[-50.0, 1.0]]))])
    with pytest.raises(MapError, match="unique"):
        predict_layout(g, [Frontier(1, np.array([[1.0, 1.0]])), Frontier(1, np.array([[1.2, 1.0]]))])
    with pytest.raises(MapError, match="no free cells"):
        predict_layout(GridMap(np.full((20, 20), -1, np.int8), RES), [])


def test_map_without_walls_gives_one_room_and_no_crash():
    data = np.full((60, 60), -1, np.int8)
    data[10:50, 10:50] = 0
    res = predict_layout(GridMap(data, RES), frontiers_of(data))
    assert len(res.rooms) == 1 and res.rooms[0].partial
