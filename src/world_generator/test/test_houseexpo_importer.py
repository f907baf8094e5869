import json

import pytest

from world_generator import world_bundle
from world_generator.houseexpo_importer import HouseExpoError, import_houseexpo
from world_generator.import_cli import import_houseexpo_main

# A 10 m x 6 m house in the HouseExpo format: the contour of the free space (with a 0.1 m
# short wall poking in from the left), a bedroom, a kitchen and a hallway.
HOUSE = {
    "id": "0a1b2c", "room_num": 3, "bbox": {"min": [0, 0], "max": [10, 6]},
    "verts": [[0, 0], [10, 0], [10, 6], [0, 6], [0, 3.1], [3.0, 3.1], [3.0, 3.0], [0, 3.0]],
    "room_category": {"bedroom": [[0, 0, 5, 3]], "kitchen": [[5, 0, 10, 6]], "hallway": [[0, 3, 5, 6]]},
}


def write(tmp_path, doc, name="house.json"):
    path = tmp_path / name
    path.write_text(json.dumps(doc) if not isinstance(doc, str) else doc)
    return str(path)


def test_import_rasterises_the_contour_and_the_rooms(tmp_path):
    world, notes = import_houseexpo(write(tmp_path, HOUSE), "house")
    assert world.free_area_m2() == pytest.approx(60.0 - 0.3, abs=0.5)
    wall = world.bitmap == 0
    assert wall[0].all() and wall[-1].all() and wall[:, 0].all() and wall[:, -1].all()
    kinds = sorted((r["category"], r["kind"]) for r in world.rooms)
    assert kinds == [("bedroom", "room"), ("hallway", "corridor"), ("kitchen", "room")]
    bedroom = next(r for r in world.rooms if r["category"] == "bedroom")
    assert bedroom["area_m2"] == pytest.approx(15.0 - 0.2, abs=0.4)
    assert ((world.labels > 0) <= world.free).all()
    r, c = world.world_to_pixel(7.5, 3.0)
    kitchen = next(r for r in world.rooms if r["category"] == "kitchen")
    assert world.labels[r, c] == kitchen["id"]
    assert notes == []


def test_overlapping_boxes_the_smaller_room_wins(tmp_path):
    doc = dict(HOUSE, room_category={"living_room": [[0, 0, 10, 6]], "toilet": [[8, 4, 10, 6]]}, room_num=2)
    world, _ = import_houseexpo(write(tmp_path, doc), "h")
    toilet = next(r for r in world.rooms if r["category"] == "toilet")
    r, c = world.world_to_pixel(9.0, 5.0)
    assert world.labels[r, c] == toilet["id"]


def test_a_self_crossing_contour_is_repaired(tmp_path):
    bowtie = dict(HOUSE, verts=[[0, 0], [6, 4], [6, 0], [0, 4]], room_category={}, room_num=0)
    world, _ = import_houseexpo(write(tmp_path, bowtie), "bowtie")
    assert world.free_area_m2() == pytest.approx(6.0, abs=0.5)  # one of the two 6 m2 triangles


def test_cli_and_world_files(tmp_path):
    assert import_houseexpo_main([write(tmp_path, HOUSE), "--out", str(tmp_path / "out"), "--resolution", "0.1"]) == 0
    world = world_bundle.read(str(tmp_path / "out" / "house"))
    assert world.resolution == 0.1 and len(world.rooms) == 3


@pytest.mark.parametrize("doc,message", [
    ("{not json", "cannot read HouseExpo JSON"),
    ({"id": "x"}, "no 'verts'"),
    ({"verts": [[0, 0], [1, 0]]}, "at least three"),
    ({"verts": [[0, 0], [1, "a"], [1, 1]]}, "pairs in metres"),
    ({"verts": HOUSE["verts"], "room_category": {"kitchen": [[0, 0, 1]]}}, "is not \\[x1, y1, x2, y2\\]"),
])
def test_bad_files_are_refused_with_a_reason(tmp_path, doc, message):
    with pytest.raises(HouseExpoError, match=message):
        import_houseexpo(write(tmp_path, doc), "bad")


def test_cli_bad_input_exit_status(tmp_path, capsys):
    assert import_houseexpo_main([str(tmp_path / "missing.json"), "--out", str(tmp_path)]) == 2
    assert "cannot read HouseExpo JSON" in capsys.readouterr().err
