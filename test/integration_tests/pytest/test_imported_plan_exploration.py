"""A floor plan drawn like the real ones (grey outside, anti-aliased walls), imported with
`import_floorplan` and explored by the real stack (`rosrun exploration_experiments experiment`) to
`no_frontiers`: an imported plan is a world like a bundled one (doc/interfaces.md, Worlds). About 60-90 s."""
import csv
import os

import cv2
import numpy as np

from exploration_experiments.episodes.experiment_cli import main as experiment
from world_generator.floorplan_cli import main as import_floorplan

RES = 0.05


def draw_plan(folder):
    """A 14 x 9 m office: a corridor along the south, three rooms north of it with 1 m doors."""
    h, w = 200, 300                      # 10 x 15 m image, the building inside with grey around
    plan = np.full((h, w), 178, np.uint8)
    gt = np.zeros((h, w), np.uint8)
    x0, y0, x1, y1 = 10, 10, 290, 190     # the building's outer wall, 0.2 m thick
    plan[y0:y1, x0:x1] = 0
    plan[y0 + 4:y1 - 4, x0 + 4:x1 - 4] = 255
    corridor_top = y1 - 4 - 50           # a 2.5 m corridor at the bottom of the image
    plan[corridor_top - 4:corridor_top, x0:x1] = 0
    for k, wall_x in enumerate((x0 + 4 + 90, x0 + 4 + 180)):
        plan[y0:corridor_top, wall_x:wall_x + 4] = 0
    for door_x in (x0 + 40, x0 + 130, x0 + 220):
        plan[corridor_top - 4:corridor_top, door_x:door_x + 20] = 255
    plan = cv2.GaussianBlur(plan, (3, 3), 0)   # anti-aliased, as drawn plans are
    plan[plan > 245] = 255
    gt[plan == 255] = 255
    gt[corridor_top - 4:corridor_top, :] = 0      # the GT separates the rooms at their doors
    cv2.imwrite(os.path.join(folder, "office.png"), plan)
    cv2.imwrite(os.path.join(folder, "office_gt.png"), gt)
    return os.path.join(folder, "office.png"), os.path.join(folder, "office_gt.png")


def test_an_imported_plan_is_explored_to_no_frontiers(tmp_path, monkeypatch, capsys):
    monkeypatch.delenv("PARTIAL_MAP_EPISODE_COMMAND", raising=False)
    plan, gt = draw_plan(str(tmp_path))
    world_dir = str(tmp_path / "office")
    assert import_floorplan([plan, "--gt", gt, "--resolution", str(RES), "--out", world_dir]) == 0
    world = os.path.join(world_dir, "office.world")
    assert os.path.isfile(world) and os.path.isfile(os.path.join(world_dir, "office_rooms.png"))
    out = str(tmp_path / "out")
    assert experiment(["--worlds", world, "--strategies", "nbv", "--runs", "1", "--time-limit", "900",
                       "--out", out]) == 0
    with open(os.path.join(out, "summary.csv")) as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == 1, capsys.readouterr()
    row = rows[0]
    assert row["world"] == "office"
    assert row["termination"] == "no_frontiers", row.get("crash_reason")
    assert float(row["explored_pct"]) >= 99.0
