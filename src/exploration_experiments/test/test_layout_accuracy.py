"""layout_accuracy: matching map_analyzer's rooms to the true rooms, the scores on hand-made polygons with known
answers, the world -> map frame transform, unmatched rooms and empty layouts, and the sweep CLI's handling of
bad input (a world without ground truth, a failing layout CLI) with the rest going on."""
import csv
import json
import math
import os
import sys

import numpy as np
import pytest
from shapely.geometry import Point, Polygon, box

from exploration_experiments.reports import layout_accuracy as accuracy
from exploration_experiments.reports import layout_accuracy_cli as cli
from exploration_experiments.reports import layout_accuracy_tables as tables


def true_rooms():
    """Two 4 x 4 rooms side by side under a 8 x 2 corridor (map frame)."""
    return [accuracy.TrueRoom(1, "room", box(0, 0, 4, 4), 16.0), accuracy.TrueRoom(2, "room", box(4, 0, 8, 4), 16.0),
            accuracy.TrueRoom(3, "corridor", box(0, 4, 8, 6), 16.0)]


def layout_room(polygon, partial=True, rid=0, real_area=0.0):
    return accuracy.LayoutRoom(rid, partial, partial, 7, real_area, 0.0, polygon)


def test_a_room_spilling_into_its_neighbour_is_over_predicted_by_that_share():
    row = accuracy.score_room(layout_room(box(0, 0, 5, 4)), true_rooms())
    assert row["gt_id"] == 1 and row["gt_kind"] == "room"
    assert row["area_m2"] == pytest.approx(20.0)
    assert row["overlap_m2"] == pytest.approx(16.0)
    assert row["iou"] == pytest.approx(16.0 / 20.0)
    assert row["area_ratio"] == pytest.approx(1.25)
    assert row["over_other_share"] == pytest.approx(0.2)
    assert row["over_outside_share"] == pytest.approx(0.0)
    assert row["under_share"] == pytest.approx(0.0)


def test_the_share_outside_every_true_room_is_told_apart_from_the_neighbours():
    row = accuracy.score_room(layout_room(box(0, -1, 4, 4)), true_rooms())
    assert row["gt_id"] == 1
    assert row["over_outside_share"] == pytest.approx(4.0 / 20.0)
    assert row["over_other_share"] == pytest.approx(0.0)
    assert row["iou"] == pytest.approx(0.8)


def test_a_room_predicted_too_small_is_under_predicted():
    row = accuracy.score_room(layout_room(box(0, 0, 2, 4)), true_rooms())
    assert row["area_ratio"] == pytest.approx(0.5)
    assert row["iou"] == pytest.approx(0.5)
    assert row["under_share"] == pytest.approx(0.5)


def test_the_match_is_the_true_room_with_the_largest_overlap_not_the_first():
    # 1 m² in room 1, 3 m² in room 2, 2 m² in the corridor.
    row = accuracy.score_room(layout_room(Polygon([(3, 3), (7, 3), (7, 4), (3, 4)]).union(box(5, 4, 7, 5))),
                              true_rooms())
    assert row["gt_id"] == 2
    assert row["overlap_m2"] == pytest.approx(3.0)
    assert row["over_other_share"] == pytest.approx(3.0 / 6.0)


def test_a_room_overlapping_no_true_room_is_unmatched_but_keeps_its_own_columns():
    row = accuracy.score_room(layout_room(box(20, 20, 22, 22), real_area=1.5), true_rooms())
    assert row["gt_id"] is None and row["iou"] is None and row["area_ratio"] is None
    assert row["area_m2"] == pytest.approx(4.0) and row["real_area_m2"] == 1.5
    # A room touching a true room only along an edge overlaps it by 0 m²: unmatched too.
    assert accuracy.score_room(layout_room(box(-2, 0, 0, 4)), true_rooms())["gt_id"] is None


def test_score_layout_counts_the_rooms_that_split_one_true_room():
    rows = accuracy.score_layout([layout_room(box(0, 0, 2, 4), rid=0), layout_room(box(2, 0, 4, 4), rid=1),
                                  layout_room(box(4, 0, 8, 4), rid=2), layout_room(box(30, 30, 31, 31), rid=3)],
                                 true_rooms())
    assert [r["gt_matches"] for r in rows] == [2, 2, 1, None]


def test_world_to_map_uses_the_start_pose_with_its_rotation():
    start = (10.0, 5.0, math.pi / 2)         # the robot starts at (10, 5) facing +y
    # One metre ahead of the robot is map (1, 0); one metre to its left is map (0, 1).
    ahead = accuracy.world_to_map(Point(10.0, 6.0), start)
    left = accuracy.world_to_map(Point(9.0, 5.0), start)
    assert (ahead.x, ahead.y) == pytest.approx((1.0, 0.0))
    assert (left.x, left.y) == pytest.approx((0.0, 1.0))
    back = accuracy.map_to_world(ahead, start)
    assert (back.x, back.y) == pytest.approx((10.0, 6.0))


def test_true_rooms_are_moved_into_the_map_frame_of_a_rotated_start():
    start = (3.0, -2.0, math.radians(25.0))
    map_room = box(1, 1, 5, 3)
    world_ring = list(accuracy.map_to_world(map_room, start).exterior.coords)[:-1]
    doc = {"rooms": [{"id": 4, "kind": "hall", "polygon": [list(p) for p in world_ring], "area_m2": 8.0},
                     {"id": 5, "kind": "room", "polygon": [[0, 0], [1, 0]]}]}       # degenerate: left out
    rooms = accuracy.true_rooms_from_document(doc, start)
    assert [r.id for r in rooms] == [4] and rooms[0].kind == "hall"
    assert rooms[0].polygon.symmetric_difference(map_room).area == pytest.approx(0.0, abs=1e-9)
    row = accuracy.score_room(layout_room(map_room), rooms)
    assert row["iou"] == pytest.approx(1.0) and row["area_ratio"] == pytest.approx(1.0)
    # Without the rotation the same room would not line up.
    unrotated = accuracy.true_rooms_from_document(doc, (3.0, -2.0, 0.0))
    assert accuracy.score_room(layout_room(map_room), unrotated)["iou"] < 0.9


def write_geojson(path, features):
    with open(path, "w") as handle:
        json.dump({"type": "FeatureCollection", "features": features}, handle)


def feature(ring, rid=0, partial=True, predicted=False, real_area=2.0):
    return {"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [ring + [ring[0]]]},
            "properties": {"id": rid, "partial": partial, "predicted": predicted, "frontier_id": 3,
                           "real_area": real_area, "external_area": 1.0}}


def test_an_empty_geojson_gives_no_rows_and_tables_that_say_so(tmp_path):
    path = str(tmp_path / "rooms.geojson")
    write_geojson(path, [])
    assert accuracy.load_layout_rooms(path) == []
    assert accuracy.score_layout([], true_rooms()) == []
    summary = tables.summarise([])
    assert summary["partial"] == 0 and summary["ratio"] is None and summary["within"] is None
    assert "0 partial" in tables.markdown([])


def test_geojson_rooms_keep_their_properties(tmp_path):
    path = str(tmp_path / "rooms.geojson")
    write_geojson(path, [feature([[0, 0], [4, 0], [4, 4], [0, 4]], rid=9, predicted=True, real_area=3.25)])
    (room,) = accuracy.load_layout_rooms(path)
    assert (room.id, room.partial, room.predicted, room.frontier_id, room.real_area) == (9, True, True, 3, 3.25)
    assert room.polygon.area == pytest.approx(16.0)


def test_missing_and_malformed_files_are_one_line_errors(tmp_path):
    with pytest.raises(accuracy.LayoutAccuracyError, match="rooms.geojson"):
        accuracy.load_layout_rooms(str(tmp_path / "rooms.geojson"))
    bad = tmp_path / "bad.geojson"
    bad.write_text('{"type": "Feature"}')
    with pytest.raises(accuracy.LayoutAccuracyError, match="FeatureCollection"):
        accuracy.load_layout_rooms(str(bad))
    with pytest.raises(accuracy.LayoutAccuracyError, match="no ground-truth rooms file"):
        accuracy.load_true_rooms(str(tmp_path / "w_rooms.json"), (0, 0, 0))


def test_unknown_area_of_a_true_room_counts_unknown_and_off_grid_cells():
    data = np.full((40, 40), accuracy.UNKNOWN, dtype=np.int8)
    data[:, :20] = 0                               # x < 2 m known (0.1 m cells, origin at 0, 0)
    grid = accuracy.OccupancyGrid(data, 0.1, (0.0, 0.0))
    unknown, known = accuracy.unknown_and_known_share(box(0, 0, 4, 4), grid)
    assert unknown == pytest.approx(8.0) and known == pytest.approx(0.5)
    # Half of this room is beyond the grid's edge (x > 4 m): unknown as well.
    unknown, known = accuracy.unknown_and_known_share(box(1, 0, 5, 4), grid)
    assert unknown == pytest.approx(12.0) and known == pytest.approx(0.25)
    row = accuracy.score_room(layout_room(box(0, 0, 4, 4), real_area=8.0), true_rooms(), grid)
    assert row["gt_unknown_m2"] == pytest.approx(8.0) and row["gt_known_share"] == pytest.approx(0.5)


def test_summarise_medians_the_matched_partial_rooms_and_counts_the_rest():
    def row(ratio, iou, partial=1, kind="room", gt=1):
        return {"world": "w", "strategy": "s", "seed": 0, "level": 20, "partial": partial, "predicted": 0,
                "gt_id": gt, "gt_kind": kind, "area_ratio": ratio, "iou": iou, "over_other_share": 0.1,
                "over_outside_share": 0.0, "under_share": 0.2, "gt_matches": 1, "real_area_m2": 2.0,
                "gt_unknown_m2": 4.0, "gt_known_share": 0.5}
    rows = [row(1.1, 0.9), row(0.5, 0.5), row(2.0, 0.4, kind="corridor"), row(None, None, gt=None),
            row(1.0, 0.95, partial=0)]
    s = tables.summarise(rows)
    assert (s["partial"], s["partial_unmatched"], s["full"]) == (4, 1, 1)
    assert s["ratio"][1] == pytest.approx(1.1)
    assert s["iou"][1] == pytest.approx(0.5)
    assert s["within"] == pytest.approx(1 / 3) and s["too_big"] == pytest.approx(1 / 3)
    assert s["corridor"] == pytest.approx(1 / 3)
    assert s["full_iou"][1] == pytest.approx(0.95)
    assert s["gain"][1] == pytest.approx(0.5) and s["gain_n"] == 3


WORLD = """floorplan
(
  name "{name}"
  bitmap "{name}.png"
  size [ 10.0 10.0 1.0 ]
  pose [ 5.0 5.0 0 0 ]
)
position
(
  name "robot"
  pose [ 2.0 2.0 0 90.0 ]
)
"""

FAKE_LAYOUT = """import json, os, sys
map_yaml, out = sys.argv[1], sys.argv[3]
if "map_40" in map_yaml:
    print("layout: error: cannot read the map", file=sys.stderr)
    sys.exit(1)
os.makedirs(out, exist_ok=True)
# The true room is world (1..5, 1..5); the robot starts at (2, 2) facing +y: in the map frame that room
# is x in [-1, 3], y in [-3, 1]. Predicted: the same room, 1 m too long in map -y.
ring = [[-1, -4], [3, -4], [3, 1], [-1, 1], [-1, -4]]
json.dump({"type": "FeatureCollection", "features": [
    {"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [ring]},
     "properties": {"id": 0, "partial": True, "predicted": True, "frontier_id": 1, "real_area": 4.0,
                    "external_area": 4.0}}]}, open(os.path.join(out, "rooms.geojson"), "w"))
"""


def make_sweep(tmp_path):
    import cv2
    root = tmp_path / "ws"
    for name in ("good", "bare"):
        folder = root / "worlds" / name
        folder.mkdir(parents=True)
        (folder / (name + ".world")).write_text(WORLD.format(name=name))
        cv2.imwrite(str(folder / (name + ".png")), np.full((100, 100), 255, np.uint8))
    (root / "worlds" / "good" / "good_rooms.json").write_text(json.dumps(
        {"world": "good", "rooms": [{"id": 1, "kind": "room", "polygon": [[1, 1], [5, 1], [5, 5], [1, 5]]}]}))
    sweep = tmp_path / "sweep"
    for world in ("good", "bare"):
        snaps = sweep / "episodes" / world / "nbv" / "a0.5" / "s0" / "snapshots"
        snaps.mkdir(parents=True)
        for level in (20, 40):
            cv2.imwrite(str(snaps / ("map_%d.pgm" % level)), np.full((60, 60), 205, np.uint8))
            (snaps / ("map_%d.yaml" % level)).write_text(
                "image: map_%d.pgm\nresolution: 0.1\norigin: [-3.0, -4.0, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n" % level)
    script = tmp_path / "fake_layout.py"
    script.write_text(FAKE_LAYOUT)
    return str(root), str(sweep), [sys.executable, str(script)]


def test_the_sweep_cli_scores_what_it_can_and_names_every_item_it_cannot(tmp_path, monkeypatch):
    root, sweep, command = make_sweep(tmp_path)
    monkeypatch.setenv("EXPLORE_WS", root)
    monkeypatch.setattr(cli, "LAYOUT_COMMAND", command)
    before = sorted(os.path.join(d, f) for d, _, fs in os.walk(sweep) for f in fs)
    out = str(tmp_path / "out")
    assert cli.main([sweep, "--out", out]) == 0
    # Nothing was written into the sweep; the computed layout is in the cache under --out.
    assert sorted(os.path.join(d, f) for d, _, fs in os.walk(sweep) for f in fs) == before
    assert os.path.isfile(os.path.join(out, "layouts", "good", "nbv", "a0.5", "s0", "map_20", "rooms.geojson"))
    with open(os.path.join(out, "layout_accuracy.csv"), newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == 1
    (row,) = rows
    assert (row["world"], row["level"], row["gt_id"], row["layout_source"]) == ("good", "20", "1", "computed")
    assert float(row["area_ratio"]) == pytest.approx(20.0 / 16.0)
    assert float(row["iou"]) == pytest.approx(16.0 / 20.0)
    assert float(row["over_outside_share"]) == pytest.approx(0.2)
    assert float(row["gt_unknown_m2"]) == pytest.approx(16.0)    # the snapshot is all unknown
    md = open(os.path.join(out, "layout_accuracy.md")).read()
    assert "bare: no ground truth" in md and "bare_rooms.json" in md
    assert "good/nbv/a0.5/s0 map_40: layout CLI exit 1: layout: error: cannot read the map" in md
    assert os.path.isfile(os.path.join(out, "layout_accuracy.png"))


def test_the_sweep_cli_reads_the_sweeps_own_layouts_and_filters_levels(tmp_path, monkeypatch):
    root, sweep, command = make_sweep(tmp_path)
    monkeypatch.setenv("EXPLORE_WS", root)
    monkeypatch.setattr(cli, "LAYOUT_COMMAND", [sys.executable, "-c", "import sys; sys.exit(3)"])
    own = os.path.join(sweep, "episodes", "good", "nbv", "a0.5", "s0", "snapshots", "map_40_layout")
    os.makedirs(own)
    write_geojson(os.path.join(own, "rooms.geojson"), [feature([[-1, -3], [3, -3], [3, 1], [-1, 1]], partial=False)])
    rows, problems = cli.score_sweep(sweep, str(tmp_path / "out"), worlds={"good"}, levels={40})
    assert problems == []
    assert [(r["level"], r["layout_source"], r["partial"]) for r in rows] == [(40, "sweep", 0)]
    assert rows[0]["iou"] == pytest.approx(1.0)
    # --recompute ignores the sweep's layout and runs the (here failing) CLI.
    rows, problems = cli.score_sweep(sweep, str(tmp_path / "out2"), worlds={"good"}, levels={40}, recompute=True)
    assert rows == [] and problems == ["good/nbv/a0.5/s0 map_40: layout CLI exit 3: no output"]


def test_the_cli_refuses_an_output_folder_inside_the_sweep(tmp_path):
    sweep = tmp_path / "sweep"
    (sweep / "episodes").mkdir(parents=True)
    assert cli.main([str(sweep), "--out", str(sweep / "acc")]) == 1
    assert cli.main([str(tmp_path / "nowhere"), "--out", str(tmp_path / "acc")]) == 1


def test_known_share_bins_are_closed_at_the_top():
    labels = [tables.known_bin({"gt_known_share": v}) for v in (0.0, 0.249, 0.25, 0.8, 0.95, 1.0)]
    assert labels == ["0-25 %", "0-25 %", "25-50 %", "75-90 %", "90-100 %", "90-100 %"]
    assert tables.known_bin({"gt_known_share": ""}) == ""
