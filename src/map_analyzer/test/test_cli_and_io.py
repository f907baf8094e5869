"""The offline tool (doc/interfaces.md), map loading, GeoJSON and the evaluation measures."""
import json
import os
import subprocess
import sys

import cv2
import numpy as np
import pytest
from shapely.geometry import box

from conftest import RES, grid
from map_analyzer import predict_layout
from map_analyzer.evaluation import evaluate, iou_matrix, match_rooms
from map_analyzer.geojson_export import rooms_feature_collection
from map_analyzer.map_io import classify_image, load_map
from map_analyzer.grid_map import MapError

HERE = os.path.dirname(os.path.abspath(__file__))
LAYOUT = os.path.join(HERE, "..", "scripts", "layout")
FIXTURE = os.path.join(HERE, "fixtures", "small_partial.yaml")


def run_layout(*args):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.join(HERE, "..", "src") + os.pathsep + env.get("PYTHONPATH", "")
    env.pop("ROS_MASTER_URI", None)  # no master needed
    return subprocess.run([sys.executable, LAYOUT] + list(args), capture_output=True, text=True, env=env, timeout=120)


def layout_main():
    """The CLI's main() in-process (one real subprocess run above proves it runs standalone)."""
    from importlib.machinery import SourceFileLoader
    import types
    loader = SourceFileLoader("layout_cli", LAYOUT)
    mod = types.ModuleType(loader.name)
    loader.exec_module(mod)
    return mod.main


class Run:
    def __init__(self, code, err):
        self.returncode, self.stderr = code, err


def run_inproc(capsys, *args):
    code = layout_main()(list(args))
    return Run(code, capsys.readouterr().err)


def test_cli_writes_the_three_outputs(tmp_path):
    out = tmp_path / "o"
    p = run_layout(FIXTURE, "--frontiers", "auto", "--out", str(out))
    assert p.returncode == 0, p.stderr
    gj = json.loads((out / "rooms.geojson").read_text())
    assert gj["type"] == "FeatureCollection" and len(gj["features"]) >= 4
    props = gj["features"][0]["properties"]
    assert set(props) == {"id", "partial", "predicted", "frontier_id", "real_area", "external_area"}
    assert any(f["properties"]["partial"] for f in gj["features"])
    ring = gj["features"][0]["geometry"]["coordinates"][0]
    assert ring[0] == ring[-1]
    # Map frame: the fixture's origin is (-2.0, 1.5); every vertex lies on the map.
    xs = [x for f in gj["features"] for x, _ in f["geometry"]["coordinates"][0]]
    assert min(xs) >= -2.0 - 1e-6 and max(xs) <= -2.0 + 189 * 0.1 + 1e-6
    t = json.loads((out / "timing.json").read_text())
    assert t["total"] > 0 and "wall_segments" in t and "geometric_prediction" in t
    img = cv2.imread(str(out / "layout.png"))
    assert img is not None and img.shape[0] > 100


def test_cli_image_input_and_no_frontiers(tmp_path, capsys):
    png = os.path.join(HERE, "fixtures", "small_partial.png")
    p = run_inproc(capsys, png, "--resolution", "0.1", "--frontiers", "none", "--out", str(tmp_path))
    assert p.returncode == 0, p.stderr
    gj = json.loads((tmp_path / "rooms.geojson").read_text())
    assert not any(f["properties"]["partial"] for f in gj["features"])


@pytest.mark.parametrize("args,words", [
    (["/no/such/map.yaml"], "no such file"),
    ([os.path.join(HERE, "fixtures", "small_partial.png")], "--resolution is required"),
    ([FIXTURE, "--param", "bogus=1"], "unknown layout parameter"),
    ([FIXTURE, "--param", "nonsense"], "NAME=VALUE"),
])
def test_cli_bad_input_exits_nonzero_with_one_line(args, words, capsys):
    p = run_inproc(capsys, *args)
    assert p.returncode != 0
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and words in lines[0]


def test_cli_corrupt_image_and_yaml(tmp_path, capsys):
    bad = tmp_path / "bad.png"
    bad.write_bytes(b"not a png")
    p = run_inproc(capsys, str(bad), "--resolution", "0.1")
    assert p.returncode != 0 and "not an image this tool can decode" in p.stderr
    y = tmp_path / "m.yaml"
    y.write_text("image: [unclosed\n")
    p = run_inproc(capsys, str(y))
    assert p.returncode != 0 and "not valid YAML" in p.stderr
    y.write_text("image: missing.png\nresolution: 0.1\norigin: [0, 0, 0]\n")
    p = run_inproc(capsys, str(y))
    assert p.returncode != 0 and "missing.png: no such file" in p.stderr


def test_map_server_classification_and_flip():
    img = np.array([[0, 254], [205, 50]], np.uint8)  # top row first, as in the file
    data = classify_image(img)
    assert data.tolist() == [[-1, 100], [100, 0]]    # bottom row first in the grid


def test_load_map_yaml_fields():
    g = load_map(FIXTURE)
    assert g.resolution == 0.1 and g.origin == (-2.0, 1.5, 0.0)
    with pytest.raises(MapError):
        load_map(FIXTURE[:-5] + ".png")


def test_geojson_uses_map_frame(two_rooms):
    data, _, _ = two_rooms
    from map_analyzer import GridMap
    g = GridMap(data, RES, (100.0, 200.0, 0.0))
    fc = rooms_feature_collection(g, predict_layout(g, []))
    xs = [x for f in fc["features"] for x, _ in f["geometry"]["coordinates"][0]]
    assert min(xs) > 99.0


def test_matching_measures():
    iou = np.array([[0.9, 0.1], [0.2, 0.4], [0.0, 0.0]])
    p, r, miou, m = match_rooms(iou, 0.5)
    assert (p, r) == (1 / 3, 1 / 2) and np.isclose(miou, 0.45) and m == [(0, 0, 0.9)]
    gt = np.zeros((10, 10), np.int32)
    gt[:, :5] = 1
    gt[:, 5:] = 2
    pred = np.zeros_like(gt)
    pred[:, :6] = 1
    iou = iou_matrix(pred, gt, 1, 2)
    assert np.isclose(iou[0, 0], 50 / 60)
    ev = evaluate([box(0, 0, 0.5, 1.0), box(0.5, 0, 1.0, 1.0)], gt, 0.1)
    assert ev["precision"] == 1.0 and ev["recall"] == 1.0 and ev["mean_iou"] > 0.99


def test_config_yaml_lists_every_parameter_with_its_default():
    import yaml
    from map_analyzer import LayoutParams
    with open(os.path.join(HERE, "..", "config", "layout_params.yaml")) as f:
        cfg = yaml.safe_load(f)
    assert cfg == LayoutParams().to_dict()
