"""The experiment command on the real stack (launch/explore.launch: simulator, grid_slam, planner,
map_analyzer, exploration, navigator): the small world, one run of each thesis strategy, two at a
time, then a resume that must run nothing. About 70-90 s on the 2-core machine."""
import csv
import json
import os

from exploration_experiments.episodes.experiment_cli import main


def _rows(out):
    with open(os.path.join(out, "summary.csv")) as handle:
        return list(csv.DictReader(handle))


def test_small_world_three_strategies_then_resume(tmp_path, monkeypatch, capsys):
    monkeypatch.delenv("PARTIAL_MAP_EPISODE_COMMAND", raising=False)
    out = str(tmp_path / "out")
    argv = ["--worlds", "small", "--strategies", "nbv,layout,layout_es", "--runs", "1", "--jobs", "2",
            "--time-limit", "900", "--out", out]
    assert main(argv) == 0
    printed = capsys.readouterr().out
    assert "estimated wall time" in printed and "actual wall time" in printed
    rows = {row["strategy"]: row for row in _rows(out)}
    assert sorted(rows) == ["layout", "layout_es", "nbv"]
    for strategy, row in rows.items():
        assert row["termination"] in ("no_frontiers", "early_stop"), (strategy, row.get("crash_reason"))
        assert float(row["explored_pct"]) > 90.0 and float(row["distance_m"]) > 1.0
        assert int(row["goals_selected"]) >= 1 and float(row["wall_time_s"]) > 0
        folder = os.path.join(out, row["episode_dir"])
        with open(os.path.join(folder, "timeseries.csv")) as handle:
            series = list(csv.DictReader(handle))
        times = [float(r["sim_time_s"]) for r in series]
        assert len(times) > 5 and times == sorted(times)
        assert float(series[-1]["explored_pct"]) >= float(series[0]["explored_pct"])
        summary = json.load(open(os.path.join(folder, "summary.json")))
        assert (summary["world"], summary["seed"], summary["alpha"]) == ("small", 0, 0.5)
    assert int(rows["nbv"]["layout_calls"]) == 0
    for strategy in ("layout", "layout_es"):
        # The layout path was taken: calls answered, or fallbacks counted (service still starting, timeout).
        assert int(rows[strategy]["layout_calls"]) + int(rows[strategy]["fallbacks"]) > 0
    report = open(os.path.join(out, "report.md")).read()
    assert "## Table 6.12 form (α = 0.5)" in report and "## Oracle bound" in report
    assert os.path.isfile(os.path.join(out, "figures", "small_a0.5_explored_vs_time.png"))
    stamps = {key: os.path.getmtime(os.path.join(out, row["episode_dir"], "summary.json"))
              for key, row in rows.items()}
    # Resume: everything is finished, nothing runs again.
    assert main(argv) == 0
    assert "3 finished before, 0 to run" in capsys.readouterr().out
    assert stamps == {key: os.path.getmtime(os.path.join(out, row["episode_dir"], "summary.json"))
                      for key, row in rows.items()}
