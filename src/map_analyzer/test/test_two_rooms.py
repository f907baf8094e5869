"""§4.3.1 end to end on the smallest case: two rooms joined by a door give two rooms."""
import numpy as np

from conftest import RES, grid
from map_analyzer import predict_layout
from map_analyzer.evaluation import evaluate


def test_two_room_map_gives_two_rooms(two_rooms):
    data, lab, _ = two_rooms
    res = predict_layout(grid(data), [])
    assert len(res.rooms) == 2
    ev = evaluate([r.polygon for r in res.rooms], lab, RES)
    assert ev["precision"] == 1.0 and ev["recall"] == 1.0
    assert ev["mean_iou"] > 0.9
    # Fully observed, no frontiers: nothing partial, nothing predicted.
    assert not any(r.partial or r.predicted for r in res.rooms)
    areas = sorted(r.polygon.area for r in res.rooms)
    assert np.allclose(areas, [25.0, 25.0], atol=1.5)


def test_timing_has_every_step(two_rooms):
    data, _, _ = two_rooms
    t = predict_layout(grid(data), []).timing
    for step in ("grid_to_image", "wall_segments", "contour", "angular_clustering", "spatial_clustering",
                 "representative_lines", "faces", "room_clustering", "partial_rooms",
                 "geometric_prediction", "areas", "total"):
        assert step in t and t[step] >= 0
    assert t["total"] >= sum(v for k, v in t.items() if k != "total") - 1e-6
