"""Acceptance tests of the bundled worlds: Table 6.1 areas, classes, reachability,
door widths, label alignment, file format and size."""
import os

import numpy as np
import pytest
import yaml
from shapely.geometry import Polygon

from world_generator import world_bundle
from world_generator.bundled_worlds import ENVIRONMENTS, RECIPES
from world_generator.world_validation import (check_borders, check_doors, check_labels, check_reachability,
                                              check_start)

import stage_syntax

TABLE_6_1 = {"env01": 1420, "env02": 1000, "env03": 3410, "env04": 1270, "env05": 1740,
             "env06": 2820, "env07": 3180, "env08": 2150, "env09": 1940, "env10": 1800}
CLASSES = {"env01": "low", "env02": "low", "env03": "medium", "env04": "medium", "env05": "medium",
           "env06": "medium", "env07": "high", "env08": "high", "env09": "high", "env10": "high"}
NAMES = list(RECIPES)


@pytest.fixture(scope="module")
def worlds(worlds_dir):
    return {n: world_bundle.read(os.path.join(worlds_dir, n)) for n in NAMES}


def test_every_bundled_world_is_there(worlds_dir):
    assert ENVIRONMENTS == sorted(TABLE_6_1)
    for n in NAMES:
        for path in world_bundle.files(os.path.join(worlds_dir, n), n).values():
            assert os.path.isfile(path), path


@pytest.mark.parametrize("name", ENVIRONMENTS)
def test_free_area_matches_table_6_1_and_class(worlds, name):
    w = worlds[name]
    assert abs(w.free_area_m2() - TABLE_6_1[name]) <= 0.10 * TABLE_6_1[name]
    assert w.meta["class"] == CLASSES[name]


def test_small_and_default_sizes(worlds):
    small, default = worlds["small"], worlds["default"]
    assert 150 <= small.free_area_m2() <= 250
    assert 4 <= sum(r["kind"] == "room" for r in small.rooms) <= 6
    assert any(r["kind"] == "corridor" for r in small.rooms)
    assert 600 <= default.free_area_m2() <= 900


@pytest.mark.parametrize("name", NAMES)
def test_world_is_sound(worlds, name):
    w = worlds[name]
    assert w.resolution == 0.05
    assert check_borders(w) == []
    assert check_start(w) == []
    assert check_labels(w) == []
    assert check_reachability(w) == []  # every ground-truth room reachable by the 0.2 m robot
    assert w.meta["doors"]
    assert check_doors(w) == []          # every door clear by more than 0.4 + 0.3 m
    for d in w.meta["doors"]:
        assert 0.9 - 1e-6 <= d["width"] <= 1.5 + 1e-6


def test_classes_have_their_structure(worlds):
    for name in ("env01", "env02"):
        assert sum(r["kind"] == "corridor" for r in worlds[name].rooms) == 1
    for name in ("env07", "env08", "env09", "env10"):
        rooms = worlds[name].rooms
        assert sum(r["kind"] == "hall" for r in rooms) >= 2
        nonconvex = [r for r in rooms if Polygon(r["polygon"]).convex_hull.area - Polygon(r["polygon"]).area > 2.0]
        assert len(nonconvex) >= 2, name


def _oblique_edges(world):
    n = 0
    for r in world.rooms:
        pts = r["polygon"] + r["polygon"][:1]
        for (x0, y0), (x1, y1) in zip(pts[:-1], pts[1:]):
            if abs(x0 - x1) > 0.05 and abs(y0 - y1) > 0.05:
                n += 1
    return n


def test_axis_aligned_except_env08_env09_env10(worlds):
    for name in NAMES:
        if name in ("env08", "env09", "env10"):
            assert _oblique_edges(worlds[name]) >= 3, name
        else:
            assert _oblique_edges(worlds[name]) == 0, name
    assert worlds["env09"].meta["params"]["rotation_deg"] != 0.0


@pytest.mark.parametrize("name", NAMES)
def test_stage_world_file(worlds_dir, worlds, name):
    w = worlds[name]
    with open(os.path.join(worlds_dir, name, name + ".world")) as f:
        entries = stage_syntax.parse(f.read())
    defines = {d[0]: d for k, d in entries if k == "define"}
    ranger = stage_syntax.get(defines["sick_like"][2], "sensor")[2]
    assert stage_syntax.get(ranger, "range") == [0.0, 10.0]
    assert stage_syntax.get(ranger, "fov") == 270.0 and stage_syntax.get(ranger, "samples") == 541.0
    robot = defines["disc_robot"]
    assert robot[1] == "position" and stage_syntax.get(robot[2], "drive") == "diff"
    assert stage_syntax.get(robot[2], "size")[:2] == [0.4, 0.4]
    floor = stage_syntax.get(entries, "floorplan")[2]
    assert stage_syntax.get(floor, "bitmap") == name + ".png"
    h, wpx = w.bitmap.shape
    size = stage_syntax.get(floor, "size")
    assert size[0] == pytest.approx(wpx * 0.05, abs=1e-3) and size[1] == pytest.approx(h * 0.05, abs=1e-3)
    pose = stage_syntax.get(floor, "pose")
    assert pose[0] == pytest.approx(w.origin[0] + size[0] / 2, abs=1e-3)
    assert pose[1] == pytest.approx(w.origin[1] + size[1] / 2, abs=1e-3)
    rpose = stage_syntax.get(stage_syntax.get(entries, "disc_robot")[2], "pose")
    assert rpose[0] == pytest.approx(w.start_pose[0], abs=1e-3)
    assert rpose[1] == pytest.approx(w.start_pose[1], abs=1e-3)
    assert rpose[3] == pytest.approx(np.degrees(w.start_pose[2]), abs=0.01)


@pytest.mark.parametrize("name", NAMES)
def test_map_yaml_matches_the_bitmap(worlds_dir, worlds, name):
    with open(os.path.join(worlds_dir, name, name + ".yaml")) as f:
        doc = yaml.safe_load(f)
    assert doc["image"] == name + ".png" and doc["resolution"] == 0.05 and doc["negate"] == 0
    assert doc["origin"][:2] == pytest.approx(list(worlds[name].origin))
    labels = worlds[name].labels
    assert labels.dtype == np.uint16 and labels.shape == worlds[name].bitmap.shape


def test_bundled_files_are_small(worlds_dir):
    total = sum(os.path.getsize(os.path.join(root, f)) for root, _, fs in os.walk(worlds_dir) for f in fs)
    assert total < 2_000_000
