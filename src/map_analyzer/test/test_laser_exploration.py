"""Partial maps by a simulated laser along a greedy frontier tour, the partial-map scores and
evaluate_layout on worlds given as folders or an index (known answers on synthetic plans)."""
import csv
import json
import math
import os
import subprocess
import sys

import cv2
import numpy as np
import pytest
from shapely.geometry import box

from conftest import RES
from map_analyzer import synthetic_maps as sm
from map_analyzer.laser_exploration import cast_scan, greedy_frontier_tour, known_grid, ray_offsets
from map_analyzer.layout_evaluation import score_layout, seen_fractions

HERE = os.path.dirname(os.path.abspath(__file__))
EVALUATE = os.path.join(HERE, "..", "scripts", "evaluate_layout")


def _one_room():
    data, lab, _ = sm.render(sm.FloorPlan([box(0, 0, 5, 4)], [], 0.2), RES, 0.0, margin=1.0)
    return data, lab


def _two_rooms():
    plan = sm.FloorPlan([box(0, 0, 5, 5), box(5, 0, 10, 5)], [box(4.9, 2.0, 5.1, 2.9)], 0.2)
    return sm.render(plan, RES, 0.0, margin=1.0)[:2]


def _centre(lab, k):
    rr, cc = np.nonzero(lab == k)
    i = np.argmin(np.hypot(rr - rr.mean(), cc - cc.mean()))
    return int(rr[i]), int(cc[i])


def test_one_scan_sees_a_convex_room_and_nothing_behind_its_walls():
    data, lab = _one_room()
    known = np.zeros(data.shape, bool)
    cast_scan(known, data != 0, _centre(lab, 1), ray_offsets(10.0, RES))
    free = data == 0
    assert known[free].all()
    wall = data == 100
    cross = np.array([[0, 1, 0], [1, 1, 1], [0, 1, 0]], np.uint8)
    face = wall & (cv2.dilate(free.astype(np.uint8), cross) > 0)
    corner = wall & (cv2.dilate(free.astype(np.uint8), np.ones((3, 3), np.uint8)) > 0)
    assert known[face].all()                      # the inner face of every wall is hit
    assert not (known & wall & ~corner).any()     # nothing beyond the first wall cell
    assert not (known & (data == -1)).any()       # nor outside the building


def test_range_and_field_of_view():
    plan = sm.FloorPlan([box(0, 0, 30, 2)], [], 0.2)
    data, lab, _ = sm.render(plan, RES, 0.0, margin=1.0)
    rr, cc = np.nonzero(lab == 1)
    pos = (int(np.median(rr)), int(cc.min()) + 5)        # 0.5 m from the west end
    known = np.zeros(data.shape, bool)
    cast_scan(known, data != 0, pos, ray_offsets(10.0, RES))
    dist = np.abs(np.arange(data.shape[1]) - pos[1]) * RES
    free = data == 0
    assert known[free & (dist[None, :] <= 9.5)].all()
    assert not known[free & (dist[None, :] > 10.1)].any()
    # A 90 deg laser looking west (heading pi) sees the west end, not the corridor to the east.
    known = np.zeros(data.shape, bool)
    cast_scan(known, data != 0, (pos[0], pos[1] + 20), ray_offsets(10.0, RES, 90.0), heading=math.pi)
    east = free & (np.arange(data.shape[1])[None, :] > pos[1] + 22)
    west = free & (np.arange(data.shape[1])[None, :] < pos[1] + 18)
    assert not known[east].any() and known[west].any()


def test_tour_sees_the_first_room_then_drives_through_the_door():
    data, lab = _two_rooms()
    start = _centre(lab, 1)
    tour = greedy_frontier_tour(data, start, RES, fractions=(0.3, 0.5, 0.7, 0.9, 0.999))
    assert tour.path[0] == start
    # The start scan sees the whole (convex) first room and part of the second through the
    # door: that is more than half of the free space, so the 30 % and 50 % maps are that scan.
    first = tour.known[0.3]
    ids, seen = seen_fractions(lab, first)
    assert list(ids) == [1, 2]
    assert seen[0] == 1.0 and 0.0 < seen[1] < 0.5
    assert 0.5 <= tour.observed[0.3] == tour.observed[0.5] < 0.75
    # Prefix maps grow, reach what was asked, and the robot ends in the second room.
    fr = sorted(tour.known)
    for a, b in zip(fr[:-1], fr[1:]):
        assert tour.observed[a] >= a and not (tour.known[a] & ~tour.known[b]).any()
    assert tour.observed[0.999] >= 0.999
    assert any(lab[p] == 2 for p in tour.path)
    assert not (tour.known[0.999] & (data == -1)).any()
    g = known_grid(data, tour.known[0.5])
    assert (g[tour.known[0.5]] == data[tour.known[0.5]]).all() and (g[~tour.known[0.5]] == -1).all()


def test_tour_is_deterministic_and_ends_when_nothing_is_left():
    data, lab, _ = sm.render(sm.corridor_office(2), RES, 0.0)
    start = _centre(lab, 1)
    a = greedy_frontier_tour(data, start, RES, fractions=(0.5, 1.0))
    b = greedy_frontier_tour(data, start, RES, fractions=(0.5, 1.0))
    assert a.path == b.path and np.array_equal(a.known[0.5], b.known[0.5])
    assert a.final_fraction > 0.99     # every room is entered (or seen) before the tour ends


class _R:
    def __init__(self, poly, obs=None):
        self.polygon = poly
        self.observed_polygon = obs if obs is not None else poly


class _Result:
    def __init__(self, rooms, contour):
        self.rooms, self.contour = rooms, contour


def test_partial_map_scores_known_answer():
    # Three 4 x 4 m rooms in a row: room 1 fully known, room 2 half known, room 3 unseen.
    lab = np.zeros((40, 120), np.int32)
    lab[:, 0:40], lab[:, 40:80], lab[:, 80:120] = 1, 2, 3
    data = np.full(lab.shape, -1, np.int8)
    data[:, 0:60] = 0
    from map_analyzer import GridMap
    grid = GridMap(data, RES)
    contour = box(0, 0, 6, 4)
    h = RES / 2  # polygons through cell centres rasterize to exactly the cells inside
    rooms = [_R(box(h, h, 4 - h, 4 - h)),                              # room 1, exact
             _R(box(4 + h, h, 8 - h, 4 - h), obs=box(4 + h, h, 6 - h, 4 - h)),  # room 2, predicted
             _R(box(h, h, 0.5 - h, 0.5 - h))]                          # a sliver on room 1: a false room
    sc = score_layout(lab, np.ones(lab.shape, bool), grid, _Result(rooms, contour))
    assert sc["true_rooms"] == 1 and sc["pred_rooms"] == 2 and sc["matches"] == 1
    assert sc["precision"] == 0.5 and sc["recall"] == 1.0
    assert sc["unmatched_pred"] == [2] and sc["unmatched_true"] == []
    assert sc["partial_true_rooms"] == 1
    assert sc["partial_iou_predicted"] == pytest.approx(1.0)
    assert sc["partial_iou_observed"] == pytest.approx(0.5)
    # Fully known, every room counts and the unjudged room-2 polygon becomes a match.
    grid_full = GridMap(np.zeros(lab.shape, np.int8), RES)
    sc = score_layout(lab, np.ones(lab.shape, bool), grid_full, _Result(rooms, box(0, 0, 12, 4)))
    assert sc["true_rooms"] == 3 and sc["pred_rooms"] == 3 and sc["matches"] == 2


def _write_world(folder, name, plan, res=RES):
    data, lab, _ = sm.render(plan, res, 0.0)
    os.makedirs(folder, exist_ok=True)
    img = np.full(data.shape, 205, np.uint8)
    img[data == 0] = 254
    img[data == 100] = 0
    cv2.imwrite(os.path.join(folder, name + ".png"), img[::-1])
    cv2.imwrite(os.path.join(folder, name + "_rooms.png"), lab[::-1].astype(np.uint16))
    with open(os.path.join(folder, name + ".yaml"), "w") as f:
        f.write("image: %s.png\nresolution: %g\norigin: [2.0, 1.0, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n" % (name, res))
    return data, lab


def _run(*args):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.join(HERE, "..", "src") + os.pathsep + env.get("PYTHONPATH", "")
    return subprocess.run([sys.executable, EVALUATE] + list(args), capture_output=True, text=True, env=env,
                          timeout=300)


def test_evaluate_layout_on_folders_and_an_index(tmp_path):
    _write_world(str(tmp_path / "office"), "office", sm.corridor_office(2))
    _, lab = _write_world(str(tmp_path / "two"), "two", sm.FloorPlan(
        [box(0, 0, 5, 5), box(5, 0, 10, 5)], [box(4.9, 2.0, 5.1, 2.9)], 0.2))
    # The index's start pose is in the world frame (origin 2, 1): the middle of room 1.
    rr, cc = _centre(lab, 1)
    with open(tmp_path / "index.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["name", "start_x", "start_y", "world"])
        w.writerow(["two", 2.0 + (cc + 0.5) * RES, 1.0 + (rr + 0.5) * RES, str(tmp_path / "two" / "two.world")])
    out = tmp_path / "eval.json"
    r = _run(str(tmp_path / "office"), "--index", str(tmp_path / "index.csv"), "--explored", "1.0,0.5",
             "--json", str(out), "--figures", str(tmp_path / "fig"))
    assert r.returncode == 0, r.stderr
    assert "summary" in r.stdout and "laser tour" in r.stdout
    res = json.load(open(out))
    names = [w["name"] for w in res["worlds"]]
    assert names == ["office", "two"]
    for w in res["worlds"]:
        full = w["rows"][0]
        assert full["explored"] == 1.0 and full["precision"] == 1.0 and full["recall"] == 1.0
        half = w["rows"][1]
        assert half["observed"] >= 0.5
    two = res["worlds"][1]
    assert two["start_cell"] == [rr, cc]
    # Half observed from room 1: room 1 fully seen and found, room 2 partial and predicted
    # at least as well as observed.
    half = two["rows"][1]
    assert half["true_rooms"] == 1 and half["recall"] == 1.0
    assert half["partial_true_rooms"] == 1
    assert half["partial_iou_predicted"] >= half["partial_iou_observed"]
    figs = sorted(os.listdir(tmp_path / "fig"))
    assert figs == ["office_050.png", "office_100.png", "two_050.png", "two_100.png"]
    assert cv2.imread(str(tmp_path / "fig" / "two_100.png")).shape[1] == 600


def test_evaluate_layout_bad_input_is_one_line(tmp_path):
    r = _run(str(tmp_path / "missing"))
    assert r.returncode == 1 and len(r.stderr.strip().splitlines()) == 1
    r = _run()
    assert r.returncode == 1 and "give a WORLD or --index" in r.stderr
