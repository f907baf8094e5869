import numpy as np

from world_generator import world_bundle
from world_generator.world_validation import (check_borders, check_doors, check_free_area, check_labels,
                                              check_reachability, check_start, door_clear_width, validate)


def test_a_generated_world_passes(small_world):
    world = world_bundle.read(small_world)
    assert validate(world, 200.0) == []


def test_narrowed_door_is_caught(small_world):
    world = world_bundle.read(small_world)
    door = world.meta["doors"][0]
    assert door_clear_width(world, door) > 0.85
    (cx, cy), (ux, uy) = door["center"], door["direction"]
    for s in np.arange(0.2, 1.0, 0.02):  # wall up all but 0.4 m of the opening
        r, c = world.world_to_pixel(cx + ux * s, cy + uy * s)
        world.bitmap[max(r - 4, 0):r + 5, max(c - 4, 0):c + 5] = 0
    assert door_clear_width(world, door) < 0.7
    assert any("door 0" in p for p in check_doors(world))


def test_closed_door_makes_a_room_unreachable(small_world):
    world = world_bundle.read(small_world)
    door = world.meta["doors"][0]
    (cx, cy), (ux, uy) = door["center"], door["direction"]
    for s in np.arange(-1.0, 1.0, 0.02):
        r, c = world.world_to_pixel(cx + ux * s, cy + uy * s)
        world.bitmap[max(r - 6, 0):r + 7, max(c - 6, 0):c + 7] = 0
    world.labels[world.bitmap == 0] = 0
    problems = check_reachability(world)
    assert problems and "room %d" % door["between"][1] in problems[0]


def test_shifted_labels_and_bad_start_and_border_are_caught(small_world):
    world = world_bundle.read(small_world)
    world.labels = np.roll(world.labels, 12, axis=1)
    assert check_labels(world)
    world = world_bundle.read(small_world)
    world.start_pose = (world.origin[0] + 0.05, world.origin[1] + 0.05, 0.0)  # in the outer wall
    assert check_start(world)
    world = world_bundle.read(small_world)
    world.bitmap = np.pad(world.bitmap, 3, constant_values=255)
    world.labels = np.pad(world.labels, 3)
    assert len(check_borders(world)) == 4
    world = world_bundle.read(small_world)
    assert check_free_area(world, 300.0)
