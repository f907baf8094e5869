"""Degenerate maps (early, tiny or wall-less known parts) give an empty or trivial layout.

Every case runs end to end through predict_layout, the entry point of both the service and
the offline tool; the last tests go through the service's request handler and the CLI.
"""
import json
import math
import os
import types
from importlib.machinery import SourceFileLoader

import cv2
import numpy as np
import pytest
from shapely.geometry import box

from conftest import RES, frontiers_of
from map_analyzer import GridMap, LayoutParams, predict_layout
from map_analyzer import faces, geometric_prediction, partial_rooms, room_clustering
from map_analyzer.areas import face_cell_counts, fill_room_geometry
from map_analyzer.face_graph import FaceGraph
from map_analyzer.frontier_assignment import FrontierCounts
from map_analyzer.representative_lines import WallLine

HERE = os.path.dirname(os.path.abspath(__file__))


# ---------------------------------------------------------------------------------- maps

def walled_room(d, r0, r1, c0, c1):
    """Free cells r0..r1-1 x c0..c1-1 with a one-cell wall on their border."""
    d[r0:r1, c0:c1] = 0
    d[r0, c0:c1] = d[r1 - 1, c0:c1] = 100
    d[r0:r1, c0] = d[r0:r1, c1 - 1] = 100


def two_rooms_apart():
    """Two closed 4 m rooms with 2 m of unknown between them (a room seen through a gap early
    in an exploration): the only internal faces are the two rooms, which are not adjacent."""
    d = np.full((60, 120), -1, np.int8)
    walled_room(d, 10, 50, 10, 50)
    walled_room(d, 10, 50, 70, 110)
    return d


def all_free():
    """Everything known and free, no walls: one face, internal."""
    return np.zeros((30, 30), np.int8)


def free_square_no_walls():
    """A 4 m free square in unknown, no occupied cell: no segment, one face, outside the contour."""
    d = np.full((60, 60), -1, np.int8)
    d[10:50, 10:50] = 0
    return d


def wall_piece_no_lines():
    """A 0.4 m free square under a 0.6 m wall piece: segments, but no wall long enough for a line."""
    d = np.full((40, 40), -1, np.int8)
    d[18:22, 18:22] = 0
    d[17, 17:23] = 100
    return d


def wall_seen_from_small_area():
    """A 2 m wall seen from a 1.5 m free square: one line, two faces, both mostly unknown."""
    d = np.full((50, 50), -1, np.int8)
    d[20:35, 20:35] = 0
    d[35, 18:38] = 100
    return d


def single_free_cell():
    d = np.full((20, 20), -1, np.int8)
    d[10, 10] = 0
    return d


def smallest_map():
    """The smallest map GridMap accepts (2 x 2), one free cell."""
    d = np.full((2, 2), -1, np.int8)
    d[0, 0] = 0
    return d


def run(d, with_frontiers):
    return predict_layout(GridMap(d, RES), frontiers_of(d) if with_frontiers else [])


def iou(a, b):
    return a.intersection(b).area / a.union(b).area


def assert_empty(res):
    assert res.rooms == [] and res.gains == {} and res.early_stop is False


def assert_one_frontier_room(res, extent_box):
    """The whole working extent is one face tied to the only frontier: one new partial room."""
    assert len(res.rooms) == 1
    r = res.rooms[0]
    assert r.partial and r.from_frontier and not r.predicted and r.frontier == 0
    assert iou(r.polygon, extent_box) > 0.999
    assert r.real_area > 0 and r.real_area == pytest.approx(r.external_area)
    assert res.gains == {0: pytest.approx(r.real_area)} and res.early_stop is False


# ------------------------------------------------------------- the empty graph of §4.3.1

def _strips():
    """Three horizontal strips y in [0, 1], [1, 2], [2, 3] of a 3 x 3 m box (two wall lines)."""
    lines = [WallLine(0.0, 1.0, np.array([[0.0, 3.0]]), 3.0), WallLine(0.0, 2.0, np.array([[0.0, 3.0]]), 3.0)]
    arr = faces.build_arrangement(lines, (0.0, 0.0, 3.0, 3.0), (30, 30), RES)
    order = np.argsort([p.centroid.y for p in arr.polygons])
    return arr, order


def test_cluster_rooms_internal_faces_without_adjacency():
    # The reported bug: internal faces with no adjacent internal face make an empty sparse
    # graph, on which scikit-learn's sort_graph_by_row_values raised IndexError.
    arr, (bottom, middle, top) = _strips()
    internal = np.zeros(arr.n_faces, dtype=bool)
    internal[[bottom, top]] = True
    groups = room_clustering.cluster_rooms(arr, internal, 0.3)
    assert [g.tolist() for g in groups] == [[min(bottom, top)], [max(bottom, top)]]


def test_cluster_rooms_one_internal_face_and_none():
    arr, (bottom, middle, top) = _strips()
    internal = np.zeros(arr.n_faces, dtype=bool)
    assert room_clustering.cluster_rooms(arr, internal, 0.3) == []
    internal[middle] = True
    assert [g.tolist() for g in room_clustering.cluster_rooms(arr, internal, 0.3)] == [[middle]]


def test_cluster_rooms_adjacent_faces_unchanged():
    # The normal path (DBSCAN) still joins faces across an unwalled edge and splits at a wall.
    arr, (bottom, middle, top) = _strips()
    internal = np.ones(arr.n_faces, dtype=bool)
    groups = room_clustering.cluster_rooms(arr, internal, 0.3)
    assert len(groups) == 3  # both lines are fully covered walls
    lines = [WallLine(0.0, 1.0, np.array([[0.0, 3.0]]), 3.0), WallLine(0.0, 2.0, np.zeros((0, 2)), 0.0)]
    arr = faces.build_arrangement(lines, (0.0, 0.0, 3.0, 3.0), (30, 30), RES)
    ys = [p.centroid.y for p in arr.polygons]
    groups = room_clustering.cluster_rooms(arr, np.ones(arr.n_faces, dtype=bool), 0.3)
    assert sorted(sorted(ys[f] > 1.0 for f in g) for g in groups) == [[False], [True, True]]


def test_no_faces_gives_an_empty_layout_in_every_later_step():
    # Not reachable through predict_layout (a map has a free cell, so the working extent has
    # an area), but every step after the arrangement accepts zero faces.
    arr = faces.build_arrangement([], (1.0, 1.0, 1.0, 1.0), (20, 20), RES)
    assert arr.n_faces == 0
    mask = np.ones((20, 20), np.uint8)
    internal, _ = faces.classify_faces(arr, mask, 0.5, RES)
    assert room_clustering.cluster_rooms(arr, internal, 0.3) == []
    counts = FrontierCounts(arr, [(np.array([1, 2]), np.array([1, 2]))])
    face_front, _ = counts.assign(5)
    graph = FaceGraph(arr)
    rooms = []
    partial_rooms.identify_partial_rooms(rooms, face_front, counts)
    partial_rooms.extend_with_frontier_faces(rooms, face_front, graph, 0.3)
    assert geometric_prediction.predict_rooms(rooms, arr, graph, LayoutParams()) == 0
    unk, out = face_cell_counts(arr, np.zeros((20, 20), bool), mask)
    fill_room_geometry(rooms, arr, unk, out, RES)
    assert rooms == [] and unk.size == 0 and out.size == 0


# ------------------------------------------------------- end to end, one test per case

@pytest.mark.parametrize("with_frontiers", [False, True])
def test_two_rooms_seen_apart(with_frontiers):
    res = run(two_rooms_apart(), with_frontiers)
    assert int(res.internal.sum()) == 2
    assert res.frontier_ids == []  # both rooms are closed: no frontier even when detected
    assert len(res.rooms) == 2
    truth = [box(1.05, 1.05, 4.95, 4.95), box(7.05, 1.05, 10.95, 4.95)]  # wall centres
    got = sorted(res.rooms, key=lambda r: r.polygon.centroid.x)
    for r, t in zip(got, truth):
        assert not r.partial and not r.predicted and r.frontier == -1
        assert iou(r.polygon, t) > 0.95
        assert r.real_area == 0.0 and r.external_area == 0.0
    assert res.gains == {} and res.early_stop is True


def test_one_face_fully_known_without_walls():
    res = run(all_free(), True)
    assert res.arrangement.n_faces == 1 and len(res.segments) == 0 and res.lines == []
    assert len(res.rooms) == 1
    r = res.rooms[0]
    assert not r.partial and r.frontier == -1 and not r.predicted
    assert iou(r.polygon, box(0, 0, 3, 3)) > 0.999
    assert r.real_area == 0.0 and r.external_area == 0.0
    assert res.gains == {} and res.early_stop is True


def test_no_wall_segments():
    d = free_square_no_walls()
    res = run(d, False)
    assert len(res.segments) == 0 and res.lines == [] and res.arrangement.n_faces == 1
    assert not res.internal.any()  # 16 of the extent's 36 m^2 are known
    assert_empty(res)
    assert_one_frontier_room(run(d, True), box(0, 0, 6, 6))


def test_segments_but_no_representative_lines():
    d = wall_piece_no_lines()
    res = run(d, False)
    assert len(res.segments) > 0 and res.lines == [] and res.arrangement.n_faces == 1
    assert_empty(res)
    assert_one_frontier_room(run(d, True), box(*res.arrangement.extent))


def test_all_faces_outside_the_contour():
    res = run(wall_seen_from_small_area(), False)
    assert len(res.lines) == 1 and res.arrangement.n_faces == 2
    assert not res.internal.any()
    assert res.contour is not None
    assert_empty(res)


def test_all_faces_outside_the_contour_with_the_frontier():
    res = run(wall_seen_from_small_area(), True)
    assert len(res.rooms) == 1
    r = res.rooms[0]
    # The face on the free side of the wall holds the frontier (§4.3.3); the one behind the wall does not.
    assert r.partial and r.from_frontier and r.frontier == 0
    assert r.polygon.bounds[3] < 3.6 and r.real_area > 0
    assert res.gains == {0: pytest.approx(r.real_area)} and res.early_stop is False


@pytest.mark.parametrize("with_frontiers", [False, True])
def test_single_free_cell(with_frontiers):
    res = run(single_free_cell(), with_frontiers)
    assert res.arrangement.n_faces == 1 and not res.internal.any()
    assert res.contour is None  # a one-cell known part has no contour polygon
    # Its frontier has one point, below the threshold of Algorithm 5: no frontier room either.
    assert_empty(res)


def test_smallest_map():
    res = run(smallest_map(), True)
    assert res.contour is None
    assert_empty(res)


# ------------------------------------------------------------ the service's handler

DEGENERATE = {
    "two_rooms_apart": (two_rooms_apart, 2, True),
    "all_free": (all_free, 1, True),
    "free_square_no_walls": (free_square_no_walls, 1, False),
    "wall_piece_no_lines": (wall_piece_no_lines, 1, False),
    "wall_seen_from_small_area": (wall_seen_from_small_area, 1, False),
    "single_free_cell": (single_free_cell, 0, False),
    "smallest_map": (smallest_map, 0, False),
}


class _FakePublisher:
    def __init__(self, *args, **kwargs):
        self.sent = []

    def get_num_connections(self):
        return 1

    def publish(self, msg):
        self.sent.append(msg)


@pytest.fixture
def service(monkeypatch):
    """The node's LayoutService built by its own __init__, with rospy's master calls stubbed
    (no ROS master), the pipeline imported as the node's __main__ does."""
    node = SourceFileLoader("layout_service_node", os.path.join(HERE, "..", "nodes", "layout_service"))
    mod = types.ModuleType(node.name)
    node.exec_module(mod)
    mod.load_pipeline()
    monkeypatch.setattr(mod.rospy, "get_param", lambda name, default=None: default)
    monkeypatch.setattr(mod.rospy, "Publisher", _FakePublisher)
    monkeypatch.setattr(mod.rospy, "Service", lambda name, *a, **k: types.SimpleNamespace(resolved_name=name))
    return mod, mod.LayoutService()


def request(mod, data, origin=(0.0, 0.0, 0.0)):
    """A PredictLayout request as the node receives it: serialised by a client, deserialised
    with the node's numpy request class; frontiers detected on the map (grid frame = map frame)."""
    from io import BytesIO
    from explore_msgs.msg import Frontier
    from explore_msgs.srv import PredictLayoutRequest
    from geometry_msgs.msg import Point
    req = PredictLayoutRequest()
    m = req.map
    m.header.frame_id = "map"
    m.info.resolution = RES
    m.info.height, m.info.width = data.shape
    m.info.origin.position.x, m.info.origin.position.y = origin[0], origin[1]
    m.info.origin.orientation.z = math.sin(origin[2] / 2)
    m.info.origin.orientation.w = math.cos(origin[2] / 2)
    m.data = data.ravel().tolist()
    for fr in frontiers_of(data, ids=None):
        pts = [Point(x=float(x), y=float(y), z=0.0) for x, y in fr.points]
        req.frontiers.append(Frontier(id=fr.id + 10, cells=pts, candidate=pts[len(pts) // 2]))
    buf = BytesIO()
    req.serialize(buf)
    return mod._PredictLayoutNumpy._request_class().deserialize(buf.getvalue())


@pytest.mark.parametrize("name", sorted(DEGENERATE))
def test_service_handler_answers_degenerate_maps(service, name):
    mod, svc = service
    make, n_rooms, early_stop = DEGENERATE[name]
    resp = svc.handle(request(mod, make()))
    assert resp.error == ""
    assert len(resp.rooms) == n_rooms and resp.early_stop is early_stop
    ids = {10 + k for k in range(len(frontiers_of(make())))}
    for r in resp.rooms:
        assert len(r.polygon.points) >= 3 and (r.frontier_id == -1 or r.frontier_id in ids)
    assert {g.frontier_id for g in resp.gains} <= ids
    if name in ("single_free_cell", "smallest_map"):
        assert len(resp.contour.points) == 0  # too small a known part for a contour polygon
    else:
        assert len(resp.contour.points) >= 3
    assert resp.compute_time_s > 0
    assert len(svc.pub.sent) == 1  # the markers were built too


def test_service_handler_refuses_a_map_without_free_cells(service):
    # Nothing known yet (all unknown) is the one documented refusal among these maps.
    mod, svc = service
    resp = svc.handle(request(mod, np.full((20, 20), -1, np.int8)))
    assert resp.error == "map has no free cells" and len(resp.rooms) == 0
    assert svc.pub.sent == []


def test_service_handler_two_rooms_apart_with_a_rotated_origin(service):
    mod, svc = service
    resp = svc.handle(request(mod, two_rooms_apart(), (3.0, -2.0, 0.5)))
    assert resp.error == "" and len(resp.rooms) == 2


# ------------------------------------------------------------------- the offline tool

def _layout_main():
    loader = SourceFileLoader("layout_cli_degenerate", os.path.join(HERE, "..", "scripts", "layout"))
    mod = types.ModuleType(loader.name)
    loader.exec_module(mod)
    return mod.main


def _write_map(tmp_path, data):
    """map_server YAML + PGM: free 254, occupied 0, unknown 205, top row first."""
    img = np.full(data.shape, 205, np.uint8)
    img[data == 0] = 254
    img[data == 100] = 0
    cv2.imwrite(str(tmp_path / "m.pgm"), img[::-1])
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: %g\norigin: [0.0, 0.0, 0.0]\n" % RES)
    return str(tmp_path / "m.yaml")


@pytest.mark.parametrize("name,n_rooms", [("two_rooms_apart", 2), ("single_free_cell", 0),
                                          ("wall_piece_no_lines", 1)])
def test_cli_degenerate_maps(tmp_path, capsys, name, n_rooms):
    path = _write_map(tmp_path, DEGENERATE[name][0]())
    code = _layout_main()([path, "--out", str(tmp_path / "o")])
    assert code == 0, capsys.readouterr().err
    gj = json.loads((tmp_path / "o" / "rooms.geojson").read_text())
    assert len(gj["features"]) == n_rooms
    assert (tmp_path / "o" / "layout.png").is_file() and (tmp_path / "o" / "timing.json").is_file()
