"""Map snapshots at explored-% levels: the schedule, and PGM + YAML files map_server (and our reader) load."""
import numpy as np
import pytest

from grid_tours.ground_truth_grid import load_ground_truth
from exploration_experiments.reports.layout_snapshots import pick_episode, snapshot_maps
from exploration_experiments.episodes.map_snapshots import SnapshotSchedule, snapshot_name, write_map


def test_each_level_fires_once_even_when_several_are_crossed_at_once():
    schedule = SnapshotSchedule((20, 40, 60, 80, 90, 95))
    assert schedule.crossed(10) == []
    assert schedule.crossed(45) == [20.0, 40.0]
    assert schedule.crossed(44) == []
    assert schedule.crossed(96) == [60.0, 80.0, 90.0, 95.0]
    assert schedule.crossed(100) == []
    assert snapshot_name(20.0) == "map_20"


def test_written_map_reads_back_with_map_server_rules(tmp_path):
    width, height = 6, 4
    data = [-1] * (width * height)
    data[0] = 0          # bottom-left: free
    data[width - 1] = 100  # bottom-right: occupied
    data[(height - 1) * width] = 10   # top-left: free (<= 25)
    data[(height - 1) * width + 1] = 50  # uncertain -> unknown
    write_map(str(tmp_path), "map_20", width, height, 0.1, (-1.0, 2.0), data)
    grid = load_ground_truth(str(tmp_path / "map_20.yaml"))
    assert grid.origin == (-1.0, 2.0) and grid.resolution == pytest.approx(0.1)
    expected = np.zeros((height, width), dtype=bool)
    expected[0, 0] = expected[height - 1, 0] = True
    assert (grid.free == expected).all()
    with pytest.raises(ValueError):
        write_map(str(tmp_path), "bad", 3, 3, 0.1, (0, 0), [0] * 8)


def test_report_picks_the_with_l_es_episode_with_snapshots(tmp_path):
    out = str(tmp_path)
    rows = []
    for strategy, seed in (("nbv", 0), ("layout", 0), ("layout_es", 1), ("layout_es", 0)):
        folder = tmp_path / "episodes" / "w" / strategy / "a0.5" / ("s%d" % seed)
        rows.append({"world": "w", "strategy": strategy, "alpha": 0.5, "seed": seed, "termination": "no_frontiers",
                     "episode_dir": str(folder.relative_to(tmp_path))})
        if (strategy, seed) != ("layout_es", 0):
            write_map(str(folder / "snapshots"), "map_40", 2, 2, 0.1, (0, 0), [0, 0, 0, 0])
            write_map(str(folder / "snapshots"), "map_20", 2, 2, 0.1, (0, 0), [0, 0, 0, 0])
    chosen = pick_episode(rows, "w", out)
    assert (chosen["strategy"], chosen["seed"]) == ("layout_es", 1)
    assert [pct for pct, _ in snapshot_maps(str(tmp_path / chosen["episode_dir"]))] == [20, 40]
    assert pick_episode(rows, "other", out) is None


def test_layout_is_rendered_by_the_analyzer_cli_and_cached(tmp_path):
    import os
    import shutil
    from exploration_experiments.reports.layout_snapshots import render_layout
    from exploration_experiments.episodes.world_resolution import repository_root
    small = os.path.join(repository_root(), "worlds", "small")
    for name in ("small.yaml", "small.png"):
        shutil.copy(os.path.join(small, name), str(tmp_path))
    image, error = render_layout(str(tmp_path / "small.yaml"))
    assert error is None and image == str(tmp_path / "small_layout" / "layout.png")
    assert open(image, "rb").read(8) == b"\x89PNG\r\n\x1a\n"
    stamp = os.path.getmtime(image)
    assert render_layout(str(tmp_path / "small.yaml")) == (image, None) and os.path.getmtime(image) == stamp
    (tmp_path / "broken.yaml").write_text("image: nothing.png\nresolution: 0.1\n")
    image, error = render_layout(str(tmp_path / "broken.yaml"))
    assert image is None and error.startswith("layout CLI exit")
