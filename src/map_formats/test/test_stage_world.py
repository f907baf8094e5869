"""Stage worldfiles: what the tools read, Stage's pixel rule, and every bad input with its `file:line:`."""
import math

import cv2
import numpy as np
import pytest

from map_formats import MapFormatError
from map_formats.stage_world import WorldFormatError, load_stage_world, obstacle_mask

GOOD = """# a comment
include "robot.inc"
resolution 0.02
define floorplan model ( color "gray30" boundary 1 )
floorplan ( name "cave" bitmap "map.png" size [10.0 6.0 0.8] pose [1 2 0 0] )
pioneer ( name "r0" pose [ -3.0 1.5 0 90 ] )
"""
ROBOT_INC = """define sick ranger ( sensor ( range [0 8.0] fov 270 samples 541 ) )
define pioneer position ( sick ( ) )
"""


def make_world(tmp_path, text=GOOD, robot_inc=ROBOT_INC, bitmap=True):
    if bitmap:
        img = np.full((6, 10), 255, np.uint8)
        img[0, :] = 0
        cv2.imwrite(str(tmp_path / "map.png"), img)
    (tmp_path / "robot.inc").write_text(robot_inc)
    (tmp_path / "w.world").write_text(text)
    return str(tmp_path / "w.world")


def test_reads_floorplan_robot_and_laser(tmp_path):
    w = load_stage_world(make_world(tmp_path))
    assert w.size == (10.0, 6.0) and w.pose == (1.0, 2.0) and w.origin == (-4.0, -1.0)
    assert w.robot_pose == pytest.approx((-3.0, 1.5, math.pi / 2))
    assert w.laser_range == 8.0
    assert w.bitmap.endswith("map.png")


def test_stage3_pose_has_no_z(tmp_path):
    text = GOOD.replace("pose [ -3.0 1.5 0 90 ]", "pose [ -3.0 1.5 45 ]")
    assert load_stage_world(make_world(tmp_path, text)).robot_pose == pytest.approx((-3.0, 1.5, math.pi / 4))


def test_stage_pixel_rule_first_channel_at_most_127(tmp_path):
    img = np.array([[127, 128, 0], [255, 200, 60]], np.uint8)
    cv2.imwrite(str(tmp_path / "b.png"), img)
    mask = obstacle_mask(str(tmp_path / "b.png"))
    # Row 0 is the bottom row of the image.
    assert mask.tolist() == [[False, False, True], [True, False, True]]


@pytest.mark.parametrize("text, message", [
    ('floorplan ( bitmap "map.png" size [10 6 1] pose [0 0 0 0]\n', "w.world:1: this ( is never closed"),
    ('floorplan ( bitmap "map.png size [10 6 1] )\n', 'w.world:1: unterminated string "map.png size [10 6 1] )'),
    ('\n\nfloorplan ( bitmap "map.png" size [10 6 1 )\n', "w.world:3: unexpected ')' inside a [ list"),
    ('floorplan ( bitmap "map.png" size [10 6 1] )\n)\n', "w.world:2: unexpected ')' at the top level"),
    ('floorplan ( bitmap "map.png" size [0 6 1] )\n', "floorplan size must be positive"),
    ('floorplan ( bitmap "map.png" size [10 -6 1] )\n', "floorplan size must be positive"),
    ('floorplan ( bitmap "map.png" size [a b] )\n', "floorplan size must be a list of numbers"),
    ('floorplan ( bitmap "none.png" size [10 6 1] )\n', "floorplan bitmap"),
    ('floorplan ( size [10 6 1] )\n', "no model with a bitmap (floorplan)"),
    ('include "missing.inc"\n', "w.world:1: include of a missing file"),
    ('define x\n', "w.world:1: malformed define"),
    ('floorplan ( bitmap "map.png" size [10 6 1] )\npioneer ( pose [1 2] )\n', "robot pose needs 3 numbers"),
])
def test_bad_world_is_refused_with_where(tmp_path, text, message):
    path = make_world(tmp_path, "include \"robot.inc\"\n" + text if "pioneer" in text else text)
    with pytest.raises(WorldFormatError) as err:
        load_stage_world(path)
    assert message.replace("w.world:", "") in str(err.value)
    if "w.world:" in message:
        # The line is counted in the world file itself, the include line included when prepended.
        shift = 1 if "pioneer" in text else 0
        line = int(message.split(":")[1]) + shift
        assert "w.world:%d:" % line in str(err.value)
    assert isinstance(err.value, MapFormatError) and "\n" not in str(err.value)


def test_recursive_include(tmp_path):
    (tmp_path / "a.inc").write_text('include "b.inc"\n')
    (tmp_path / "b.inc").write_text('include "a.inc"\n')
    (tmp_path / "w.world").write_text('include "a.inc"\n')
    with pytest.raises(WorldFormatError, match=r"include cycle \(w.world -> a.inc -> b.inc -> a.inc\)"):
        load_stage_world(str(tmp_path / "w.world"))


def test_non_utf8_bytes_name_their_line(tmp_path):
    (tmp_path / "w.world").write_bytes(b'resolution 0.02\n\nfloorplan ( name "\xff\xfe" )\n')
    with pytest.raises(WorldFormatError, match=r"w.world:3: bytes that are not UTF-8 text"):
        load_stage_world(str(tmp_path / "w.world"))


def test_bitmap_that_is_not_an_image(tmp_path):
    path = make_world(tmp_path, bitmap=False)
    (tmp_path / "map.png").write_bytes(b"definitely not a png")
    w = load_stage_world(path)   # the world itself is fine; the bitmap fails when it is read
    with pytest.raises(MapFormatError, match="not an image this tool can decode"):
        obstacle_mask(w.bitmap)


def test_missing_world_file(tmp_path):
    with pytest.raises(WorldFormatError, match="no such file"):
        load_stage_world(str(tmp_path / "none.world"))


def test_bundled_worlds_load(tmp_path):
    import glob
    import os
    root = os.path.join(os.path.dirname(__file__), "..", "..", "..", "worlds")
    worlds = sorted(glob.glob(os.path.join(root, "*", "*.world")))
    assert len(worlds) >= 10
    for path in worlds:
        w = load_stage_world(path)
        mask = obstacle_mask(w.bitmap)
        assert w.robot_pose is not None and mask.any() and not mask.all()
