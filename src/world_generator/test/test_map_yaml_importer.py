import os

import cv2
import numpy as np
import pytest

from world_generator import world_bundle
from world_generator.import_cli import import_map_main
from world_generator.map_yaml_importer import MapImportError, classify, import_map


def write_map(tmp_path, img, yaml_text=None, name="m"):
    cv2.imwrite(str(tmp_path / (name + ".pgm")), img)
    text = yaml_text or ("image: %s.pgm\nresolution: 0.1\norigin: [-2.0, -1.0, 0.0]\n"
                         "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" % name)
    (tmp_path / (name + ".yaml")).write_text(text)
    return str(tmp_path / (name + ".yaml"))


def two_room_map():
    """A 6 m x 4 m map at 0.1 m/px: unknown margin (205), walls (0), two rooms and a door."""
    img = np.full((50, 70), 205, np.uint8)
    img[5:45, 5:65] = 0
    img[6:44, 6:34] = 254
    img[6:44, 36:64] = 254
    img[20:30, 34:36] = 254  # 1 m door
    return img


def test_classification_follows_map_server():
    gray = np.array([[0, 100, 160, 205, 254]], np.uint8)
    # p = (255 - v) / 255 -> 1.0, 0.61, 0.37, 0.196, 0.004: wall, unknown, unknown, unknown, free
    assert classify(gray, 0, 0.65, 0.196, "wall").tolist() == [[0, 0, 0, 0, 255]]
    assert classify(gray, 0, 0.65, 0.196, "free").tolist() == [[0, 255, 255, 255, 255]]
    assert classify(gray, 1, 0.65, 0.196, "wall").tolist() == [[255, 0, 0, 0, 0]]


def test_import_crops_to_the_walls_and_keeps_world_coordinates(tmp_path):
    world, notes = import_map(write_map(tmp_path, two_room_map()), "m")
    # Free pixels span rows 6..43, columns 6..63; 0.3 m (3 px) of wall is kept around them.
    assert world.bitmap.shape == (38 + 6, 58 + 6)
    assert world.origin == pytest.approx((-2.0 + 0.3, -1.0 + 0.3))
    wall = world.bitmap == 0
    assert wall[0].all() and wall[-1].all() and wall[:, 0].all() and wall[:, -1].all()
    assert world.free_area_m2() == pytest.approx((28 * 38 * 2 + 20) * 0.01)
    assert world.rooms == [] and any("no --labels" in n for n in notes)
    r, c = world.start_pixel()
    assert world.bitmap[r, c] == 255


def test_free_space_on_the_border_gets_a_wall_frame(tmp_path):
    img = np.full((20, 30), 254, np.uint8)
    img[5:8, 5:8] = 0
    world, notes = import_map(write_map(tmp_path, img), "open")
    wall = world.bitmap == 0
    assert wall[0].all() and wall[-1].all() and wall[:, 0].all() and wall[:, -1].all()
    assert any("frame" in n for n in notes)


def test_labels_and_kinds_come_along(tmp_path, small_world):
    name = os.path.basename(small_world)
    base = os.path.join(small_world, name)
    world, _ = import_map(base + ".yaml", "copy", labels_path=base + "_rooms.png", rooms_path=base + "_rooms.json")
    original = world_bundle.read(small_world)
    assert (world.bitmap == original.bitmap).all() and (world.labels == original.labels).all()
    assert world.origin == pytest.approx(original.origin)
    assert [r["kind"] for r in world.rooms] == [r["kind"] for r in original.rooms]


@pytest.mark.parametrize("yaml_text,message", [
    ("image: m.pgm\nresolution: 0.1\n", "missing key 'origin'"),
    ("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n", "resolution must be > 0"),
    ("image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0.5]\n", "rotated map origin"),
    ("image: nothere.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n", "nothere.pgm: no such file"),
    ("[1, 2", "not valid YAML"),
])
def test_bad_maps_are_refused_with_a_reason(tmp_path, yaml_text, message):
    path = write_map(tmp_path, two_room_map(), yaml_text)
    with pytest.raises(MapImportError, match=message.replace("(", r"\(")):
        import_map(path, "m")


def test_cli_writes_a_world_and_fails_cleanly(tmp_path, capsys):
    path = write_map(tmp_path, two_room_map())
    assert import_map_main([path, "--out", str(tmp_path / "out"), "--start", "0.5,1.0,0"]) == 0
    world = world_bundle.read(str(tmp_path / "out" / "m"))
    assert world.start_pose == pytest.approx((0.5, 1.0, 0.0))
    (tmp_path / "bad.pgm").write_bytes(b"not an image")
    (tmp_path / "bad.yaml").write_text("image: bad.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n")
    assert import_map_main([str(tmp_path / "bad.yaml"), "--out", str(tmp_path / "out")]) == 2
    assert "not an image this tool can decode" in capsys.readouterr().err
    assert import_map_main([path, "--out", str(tmp_path / "out"), "--start=-1.45,1.0"]) == 1
    assert "inside a wall" in capsys.readouterr().err
