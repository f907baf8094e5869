"""World resolution (bundled name / .world / .yaml) and reading the full map from Stage and map_server files."""
import math
import os

import cv2
import numpy as np
import pytest

from grid_tours.ground_truth_grid import load_ground_truth
from map_formats.stage_world import WorldFormatError, load_stage_world
from exploration_experiments.episodes.world_resolution import resolve_world, resolve_worlds

WORLD = """# a Stage 4 world
include "inc/robot.inc"
resolution 0.02
define floorplan model ( color "gray30" obstacle_return 1 )
floorplan ( name "tiny" bitmap "tiny.png" size [ 4.0 2.0 1.0 ] pose [ 1.0 0.0 0 0 ] )
bot ( name "r0" pose [ 0.5 0.25 0 90 ] )
"""
ROBOT_INC = """define my_laser ranger ( sensor( range [ 0.0 6.5 ] fov 270.0 samples 541 ) )
define base position ( size [ 0.4 0.4 0.25 ] drive "diff" )
define bot base ( my_laser( pose [ 0 0 0 0 ] ) )
"""


def write_tiny_world(folder):
    """4 m x 2 m bitmap at 0.05 m/px (80 x 40): a wall border, a 2-px wall at x = 1 m with a 0.5 m door."""
    image = np.full((40, 80), 255, dtype=np.uint8)
    image[0, :] = image[-1, :] = image[:, 0] = image[:, -1] = 0
    image[:, 40:42] = 0
    image[4:14, 40:42] = 255          # the door near the image top = high y
    cv2.imwrite(os.path.join(folder, "tiny.png"), image)
    os.makedirs(os.path.join(folder, "inc"), exist_ok=True)
    with open(os.path.join(folder, "inc", "robot.inc"), "w") as handle:
        handle.write(ROBOT_INC)
    with open(os.path.join(folder, "tiny.world"), "w") as handle:
        handle.write(WORLD)
    return os.path.join(folder, "tiny.world")


def test_stage_world_with_includes_and_define_chains(tmp_path):
    world = load_stage_world(write_tiny_world(str(tmp_path)))
    assert world.size == (4.0, 2.0) and world.origin == (-1.0, -1.0)
    assert world.robot_pose == pytest.approx((0.5, 0.25, math.pi / 2))
    assert world.laser_range == 6.5
    assert world.bitmap == os.path.join(str(tmp_path), "tiny.png")


def test_ground_truth_grid_from_world_is_y_up_and_coarsened(tmp_path):
    grid = load_ground_truth(write_tiny_world(str(tmp_path)))
    assert grid.resolution == pytest.approx(0.1) and grid.free.shape == (20, 40)
    assert grid.origin == (-1.0, -1.0) and grid.laser_range == 6.5
    door = grid.free[:, 20]                 # the wall column: free only in the door
    # Image rows 4..13 (from the top) are y-up rows 26..35 px = coarse rows 13..17 (y = 0.3 .. 0.8 m).
    assert np.flatnonzero(door).tolist() == [13, 14, 15, 16, 17]
    assert grid.free_area_m2 == pytest.approx(float(grid.free.sum()) * 0.01)


def test_yaml_uses_its_sibling_world_for_the_start(tmp_path):
    write_tiny_world(str(tmp_path))
    yaml_path = os.path.join(str(tmp_path), "tiny.yaml")
    with open(yaml_path, "w") as handle:
        handle.write("image: tiny.png\nresolution: 0.05\norigin: [-1.0, -1.0, 0.0]\nnegate: 0\n"
                     "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    grid = load_ground_truth(yaml_path)
    assert grid.start == pytest.approx((0.5, 0.25, math.pi / 2)) and grid.free.shape == (20, 40)
    os.unlink(os.path.join(str(tmp_path), "tiny.world"))
    assert load_ground_truth(yaml_path).start is None


@pytest.mark.parametrize("text, reason", [
    ("floorplan ( bitmap \"missing.png\" size [1 1 1] )", "does not exist"),
    ("floorplan ( bitmap \"x.png\" size [1 1 1] ", "this \\( is never closed"),
    ("resolution 0.02\n", "no model with a bitmap"),
    ("define floorplan", "malformed define"),
])
def test_malformed_worlds_give_one_line_reasons(tmp_path, text, reason):
    path = os.path.join(str(tmp_path), "bad.world")
    with open(path, "w") as handle:
        handle.write(text)
    with pytest.raises(WorldFormatError, match=reason):
        load_stage_world(path)


def test_world_resolution(tmp_path):
    root = str(tmp_path)
    os.makedirs(os.path.join(root, "worlds", "small"))
    open(os.path.join(root, "worlds", "small", "small.world"), "w").close()
    assert resolve_world("small", root) == ("small", os.path.join(root, "worlds", "small", "small.world"))
    other = os.path.join(root, "elsewhere.yaml")
    open(other, "w").close()
    assert resolve_worlds("small, %s" % other, root)[1] == ("elsewhere", other)
    with pytest.raises(ValueError, match="no bundled world 'env99'.*bundled: small"):
        resolve_world("env99", root)
    with pytest.raises(ValueError, match="does not exist"):
        resolve_world(os.path.join(root, "nope.world"), root)
    with pytest.raises(ValueError, match="expected a bundled name"):
        resolve_world(os.path.join(root, "map.pgm"), root)
