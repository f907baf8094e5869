"""The pipeline analyses the known part's window of a large, mostly unknown grid (
a SLAM map grows with slack around the known part); the answer must be the whole grid's: the
same rooms, polygons, areas, gains, segments and lines, bit for bit (every step computes in the
grid frame; only image filters and cell look-ups use the window)."""
import numpy as np
import pytest
import shapely

from conftest import RES, frontiers_of, unknown_box
from map_analyzer import GridMap, LayoutParams, pipeline, predict_layout
from map_analyzer import synthetic_maps as sm


def _padded(data, top, bottom, left, right):
    return np.pad(data, ((bottom, top), (left, right)), constant_values=-1)


def _whole_grid(monkeypatch, g, fr, params=None):
    with monkeypatch.context() as m:
        m.setattr(pipeline, "_crop_window", lambda *a: None)
        return predict_layout(g, fr, params)


def _same(a, b):
    assert len(a.rooms) == len(b.rooms)
    for ra, rb in zip(a.rooms, b.rooms):
        assert ra.faces == rb.faces and ra.partial == rb.partial and ra.predicted == rb.predicted
        assert ra.frontier == rb.frontier
        assert shapely.equals_exact(ra.polygon, rb.polygon, tolerance=0.0)
        assert shapely.equals_exact(ra.observed_polygon, rb.observed_polygon, tolerance=0.0)
        assert ra.real_area == rb.real_area
        assert ra.external_area == rb.external_area
    assert a.gains.keys() == b.gains.keys()
    assert a.gains == b.gains
    assert a.early_stop == b.early_stop
    assert shapely.equals_exact(a.contour, b.contour, tolerance=0.0)
    assert np.array_equal(a.segments, b.segments)
    assert len(a.lines) == len(b.lines)
    for la, lb in zip(a.lines, b.lines):
        assert la.alpha == lb.alpha and la.offset == lb.offset
        assert np.array_equal(la.intervals, lb.intervals)


@pytest.mark.parametrize("angle", [0.0, 23.0])
@pytest.mark.parametrize("pad", [(80, 0, 0, 80), (60, 70, 90, 40)])
def test_window_gives_the_whole_grids_answer(monkeypatch, angle, pad):
    data, _, _ = sm.render(sm.grid_office(3, 2), RES, angle)
    h, w = data.shape
    seen = unknown_box(data, 0.55 * w * RES, 0, w * RES, h * RES)   # partial: frontiers, predictions
    d = _padded(seen, *pad)
    g = GridMap(d, RES, (-4.0, 2.5, 0.2))
    fr = frontiers_of(d)
    for f in fr:
        f.points = g.to_map(f.points)
    assert pipeline._crop_window(d, RES, LayoutParams()) is not None
    a = predict_layout(g, fr)
    b = _whole_grid(monkeypatch, g, fr)
    assert len(a.rooms) >= 4 and any(r.partial for r in a.rooms) and a.gains
    _same(a, b)
    # The arrangement in the grid frame, as offline tools and tests read it.
    arr_a, arr_b = a.arrangement, b.arrangement
    assert arr_a.labels.shape == d.shape and np.array_equal(arr_a.labels, arr_b.labels)
    assert arr_a.extent == arr_b.extent
    assert np.array_equal(arr_a.edge_a, arr_b.edge_a)


def test_window_keeps_a_margin_of_unknown_and_skips_small_gains():
    p = LayoutParams()
    d = np.full((400, 500), -1, np.int8)
    d[100:150, 200:260] = 0
    r0, r1, c0, c1 = pipeline._crop_window(d, RES, p)
    m = pipeline.window_margin(RES, p)
    assert m * RES >= p.extent_margin + RES and (r0, r1, c0, c1) == (100 - m, 150 + m, 200 - m, 260 + m)
    assert pipeline._crop_window(np.zeros((50, 50), np.int8), RES, p) is None
