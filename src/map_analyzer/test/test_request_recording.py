"""Recording of layout-service requests (~record_dir) and their replay (benchmark_latency --replay).

The node's handler records real requests; loading them back must give the same grid and
frontiers, and replaying them through ros_service_call.answer (the function the node calls) must
give the very answer the node gave.
"""
import glob
import json
import os
import types
from importlib.machinery import SourceFileLoader

import numpy as np
import pytest

from conftest import RES, frontiers_of, unknown_box
from map_analyzer import GridMap
from map_analyzer import synthetic_maps as sm
from map_analyzer.request_recording import load_request, recorded_requests, save_request

HERE = os.path.dirname(os.path.abspath(__file__))


class _FakePublisher:
    def __init__(self, *args, **kwargs):
        self.sent = []

    def get_num_connections(self):
        return 0


def _node(monkeypatch, record_dir):
    node = SourceFileLoader("layout_service_rec", os.path.join(HERE, "..", "nodes", "layout_service"))
    mod = types.ModuleType(node.name)
    node.exec_module(mod)
    mod.load_pipeline()
    params = {"~": {"record_dir": str(record_dir)}}
    monkeypatch.setattr(mod.rospy, "get_param", lambda name, default=None: params.get(name, default))
    monkeypatch.setattr(mod.rospy, "get_name", lambda: "/map_analyzer")
    monkeypatch.setattr(mod.rospy, "Publisher", _FakePublisher)
    monkeypatch.setattr(mod.rospy, "Service", lambda name, *a, **k: types.SimpleNamespace(resolved_name=name))
    return mod, mod.LayoutService()


def _maps():
    """A corridor office seen growing: three partial maps and the whole, with rotated origin."""
    data, _, _ = sm.render(sm.grid_office(2, 1), RES, 0.0)
    h, w = data.shape
    out = []
    for frac in (0.35, 0.6, 1.0):
        d = unknown_box(data, w * RES * frac, 0, w * RES, h * RES) if frac < 1 else data
        out.append(d)
    return out


def test_save_and_load_round_trip(tmp_path):
    data = _maps()[0]
    g = GridMap(data, RES, (1.5, -2.0, 0.3))
    fr = frontiers_of(data, ids=None)
    fr[0].points = g.to_map(fr[0].points)
    save_request(str(tmp_path), 7, g, fr, {"queue_wait_s": 0.25})
    (path,) = recorded_requests(str(tmp_path))
    g2, fr2, meta = load_request(path)
    assert g2.data.dtype == np.int8 and np.array_equal(g2.data, data)
    assert g2.resolution == g.resolution and np.allclose(g2.origin, g.origin)
    assert [f.id for f in fr2] == [f.id for f in fr]
    for a, b in zip(fr, fr2):
        assert np.array_equal(np.asarray(a.points), b.points)
    assert meta["seq"] == 7 and meta["queue_wait_s"] == 0.25 and meta["cells"] == data.size
    assert meta["frontiers"] == len(fr) and meta["free_area_m2"] == pytest.approx((data == 0).sum() * RES * RES)


def test_node_records_and_replay_gives_the_same_answers(tmp_path, monkeypatch):
    from explore_msgs.srv import PredictLayoutResponse
    from map_analyzer import LayoutParams
    from map_analyzer.ros_service_call import answer, request_message
    mod, svc = _node(monkeypatch, tmp_path)
    assert svc.recorder is not None
    sent, resps = [], []
    for k, data in enumerate(_maps()):
        g = GridMap(data, RES, (3.0, -2.0, 0.5 * k))
        fr = frontiers_of(data, ids=[10 + i for i in range(len(frontiers_of(data)))])
        for f in fr:
            f.points = g.to_map(f.points)
        req = request_message(g, fr, mod._PredictLayoutNumpy._request_class)
        resps.append(svc.handle(req))
        sent.append((g, fr))
    svc.recorder.queue.join()  # written by the recorder's thread
    files = recorded_requests(str(tmp_path))
    assert len(files) == 3 and len(glob.glob(os.path.join(str(tmp_path), "*", "session.json"))) == 1
    for (g, fr), resp, path in zip(sent, resps, files):
        assert resp.error == "" and len(resp.rooms) >= 2
        g2, fr2, meta = load_request(path)
        assert np.array_equal(g2.data, g.data) and np.allclose(g2.origin, g.origin, atol=1e-6)
        assert [f.id for f in fr2] == [f.id for f in fr]
        for a, b in zip(fr, fr2):
            assert np.allclose(a.points, b.points, atol=1e-6)  # geometry_msgs/Point is float64
        assert meta["rooms"] == len(resp.rooms) and meta["error"] == ""
        assert meta["queue_wait_s"] >= 0 and meta["in_progress"] == 0
        assert meta["compute_time_s"] == pytest.approx(resp.compute_time_s)
        steps = meta["timing_s"]
        for k in ("decode", "wall_segments", "faces", "geometric_prediction", "encode", "markers", "total"):
            assert steps[k] >= 0
        # Replay: the same function the node calls, on the loaded recording.
        again = answer(request_message(g2, fr2, mod._PredictLayoutNumpy._request_class), LayoutParams(),
                       PredictLayoutResponse).resp
        assert again.error == "" and again.early_stop == resp.early_stop
        assert [(r.partial, r.predicted, r.frontier_id) for r in again.rooms] == \
            [(r.partial, r.predicted, r.frontier_id) for r in resp.rooms]
        for r1, r2 in zip(again.rooms, resp.rooms):
            assert [(p.x, p.y) for p in r1.polygon.points] == [(p.x, p.y) for p in r2.polygon.points]
        assert [(x.frontier_id, x.gain) for x in again.gains] == [(x.frontier_id, x.gain) for x in resp.gains]


def test_recording_is_off_by_default(monkeypatch):
    monkeypatch.delenv("MAP_ANALYZER_RECORD_DIR", raising=False)
    mod, svc = _node(monkeypatch, "")
    assert svc.recorder is None


def test_replay_benchmark_reports_per_plan_and_step(tmp_path, capsys):
    os.makedirs(str(tmp_path / "plan_a"))
    for k, data in enumerate(_maps()):
        save_request(str(tmp_path / "plan_a"), k, GridMap(data, RES), frontiers_of(data), {})
    script = SourceFileLoader("benchmark_latency", os.path.join(HERE, "..", "scripts", "benchmark_latency"))
    mod = types.ModuleType(script.name)
    script.exec_module(mod)
    out_json = tmp_path / "r.json"
    assert mod.main(["--replay", str(tmp_path / "plan_a"), "--json", str(out_json),
                     "--answers", str(tmp_path / "a.json.gz")]) == 0
    text = capsys.readouterr().out
    assert "plan_a: 3 calls" in text and "wall_segments" in text
    rep = json.loads(out_json.read_text())["plans"][0]
    assert rep["calls"] == 3 and rep["errors"] == 0 and rep["cells"]["max"] == _maps()[0].size
    assert 0 < rep["total_s"]["p50"] <= rep["total_s"]["p95"] <= rep["total_s"]["max"]
    assert set(rep["steps_s"]) >= {"decode", "wall_segments", "faces", "areas", "encode"}
    assert mod.main(["--compare-answers", str(tmp_path / "a.json.gz"), str(tmp_path / "a.json.gz")]) == 0
    assert "plan_a: 0 of 3 calls differ" in capsys.readouterr().out
