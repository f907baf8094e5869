"""The soak benchmark's ROS-free parts: process labels and VmRSS from /proc text, the per-node figures,
patrol goal cells, log sizes."""
import random

import pytest

from exploration_experiments.soak.log_sizes import file_sizes
from exploration_experiments.soak.memory_figures import node_figures, within_bound
from exploration_experiments.soak.node_memory import process_label, resident_kib
from exploration_experiments.soak.patrol_goals import free_goal_cells, pick_goal


def test_process_label_is_the_node_name_or_the_ros_program():
    assert process_label(["/ws/devel/lib/stage_like_sim/simulator", "__name:=simulator", "__log:=/x"]) == "simulator"
    assert process_label(["/usr/bin/python3", "/usr/bin/rosmaster", "--core", "-p", "1234"]) == "rosmaster"
    assert process_label(["/usr/bin/python3", "/usr/bin/roslaunch", "-p", "1234", "x.launch"]) == "roslaunch"
    assert process_label(["/bin/sh", "-c", "true"]) is None


def test_resident_kib_reads_vmrss():
    assert resident_kib("Name:\tsim\nVmPeak:\t 9 kB\nVmRSS:\t   12345 kB\n") == 12345
    assert resident_kib("Name:\tzombie\nState:\tZ\n") is None


def test_figures_take_the_first_sample_after_settling_as_reference():
    samples = [(0.0, {"a": 50}), (300.0, {"a": 90}), (600.0, {"a": 100, "b": 10}), (1200.0, {"a": 130, "b": 10}),
               (1800.0, {"a": 105, "b": 10})]
    f = node_figures(samples, settled_s=600.0)
    assert f["a"]["settled_kib"] == 100 and f["a"]["settled_at_s"] == 600.0
    assert f["a"]["max_kib"] == 130 and f["a"]["final_kib"] == 105
    assert f["a"]["final_growth_pct"] == pytest.approx(5.0)
    assert f["a"]["max_growth_pct"] == pytest.approx(30.0)
    assert f["b"]["final_growth_pct"] == 0.0
    assert within_bound(f, 10.0) == ["a"]


def test_growth_after_the_exploration_ended_is_against_its_last_sample():
    samples = [(600.0, {"a": 100}), (1200.0, {"a": 150}), (1800.0, {"a": 153})]
    f = node_figures(samples, settled_s=600.0, split_s=1500.0)
    assert f["a"]["split_kib"] == 150
    assert f["a"]["after_split_growth_pct"] == pytest.approx(2.0)
    assert "split_kib" not in node_figures(samples)["a"]


def test_a_node_gone_before_settling_has_no_growth():
    f = node_figures([(0.0, {"early": 5}), (700.0, {"other": 1})], settled_s=600.0)
    assert f["early"]["settled_kib"] is None and f["early"]["final_growth_pct"] is None
    assert within_bound(f) == []


def test_free_goal_cells_keep_the_clearance_from_walls_and_unknown_space():
    # 7 x 5 map: free inside a wall ring, one unknown cell at (5, 2).
    width, height = 7, 5
    data = []
    for row in range(height):
        for col in range(width):
            edge = row in (0, height - 1) or col in (0, width - 1)
            data.append(100 if edge else 0)
    data[2 * width + 5] = -1
    assert free_goal_cells(data, width, height, 1) == [(2, 2), (3, 2)]
    assert free_goal_cells(data, width, height, 0) == [(c, r) for r in (1, 2, 3) for c in range(1, 6)
                                                      if (c, r) != (5, 2)]
    assert free_goal_cells(data, width, height, 3) == []


def test_pick_goal_prefers_a_far_cell_and_is_seeded():
    cells = [(0, 0), (100, 0)]
    a = pick_goal(random.Random(1), cells, 0.05, (-1.0, 0.0), away_from_xy=(-0.975, 0.025), min_distance_m=3.0)
    assert a == pytest.approx((4.025, 0.025))
    assert pick_goal(random.Random(1), [], 0.05, (0.0, 0.0)) is None
    assert pick_goal(random.Random(5), cells, 0.05, (0, 0)) == pick_goal(random.Random(5), cells, 0.05, (0, 0))


def test_file_sizes_walk_the_log_folders(tmp_path):
    (tmp_path / "logs" / "sub").mkdir(parents=True)
    (tmp_path / "logs" / "launch.log").write_bytes(b"x" * 10)
    (tmp_path / "logs" / "sub" / "rosout.log").write_bytes(b"y" * 3)
    sizes = file_sizes(str(tmp_path / "logs"), str(tmp_path / "missing"))
    assert sizes == {"logs/launch.log": 10, "logs/sub/rosout.log": 3}
