import numpy as np
import pytest
from shapely.geometry import LineString, box

from world_generator.floor_plan import Door, FloorPlan, Region, Wall
from world_generator.rasterization import rasterize


def two_rooms():
    """Two 4 m x 3 m rooms side by side, a 1 m door in the 0.2 m wall between them."""
    a, b = Region(1, "room", box(0, 0, 4, 3)), Region(2, "room", box(4, 0, 8, 3))
    outline = [((0, 0), (8, 0)), ((8, 0), (8, 3)), ((8, 3), (0, 3)), ((0, 3), (0, 0))]
    walls = [Wall(LineString(s), 0.3, (1, 0)) for s in outline]
    walls.append(Wall(LineString([(4, 0), (4, 3)]), 0.2, (1, 2)))
    door = Door((4.0, 1.5), (0.0, 1.0), 1.0, 0.2, (1, 2))
    return FloorPlan([a, b], walls, [door], (2.0, 1.5, 0.0))


def test_images_share_one_grid_and_walls_touch_every_border():
    r = rasterize(two_rooms(), 0.05)
    assert r.bitmap.shape == r.labels.shape and r.labels.dtype == np.uint16
    assert r.bitmap.shape == (66, 166)  # (3 + 0.3) x (8 + 0.3) m at 0.05 m/px
    wall = r.bitmap == 0
    assert wall[0].all() and wall[-1].all() and wall[:, 0].all() and wall[:, -1].all()
    assert r.origin == pytest.approx((-0.15, -0.15))


def test_label_areas_and_alignment():
    r = rasterize(two_rooms(), 0.05)
    # Room 1 inside its walls: (4 - 0.15 - 0.1) x (3 - 0.3) m.
    area1 = (r.labels == 1).sum() * 0.05 ** 2
    assert area1 == pytest.approx(3.75 * 2.7, abs=0.3)
    assert ((r.labels > 0) == (r.bitmap == 255)).all()
    row, col = r.world_to_pixel(6.0, 1.0)
    assert r.labels[row, col] == 2
    x, y = r.pixel_to_world(row, col)
    assert x == pytest.approx(6.0, abs=0.05) and y == pytest.approx(1.0, abs=0.05)


def test_door_is_carved_through_the_wall():
    r = rasterize(two_rooms(), 0.05)
    row_door, col = r.world_to_pixel(4.0, 1.5)
    row_wall, _ = r.world_to_pixel(4.0, 0.5)
    assert r.bitmap[row_door, col] == 255
    assert r.bitmap[row_wall, col] == 0
    rows = [r.world_to_pixel(4.0, y)[0] for y in np.arange(0.2, 2.8, 0.025)]
    free_run = sum(r.bitmap[rr, col] == 255 for rr in set(rows)) * 0.05
    assert free_run == pytest.approx(1.0, abs=0.1)
