"""The generator is deterministic: the committed bundled worlds are what their recipes give.

Every world is rebuilt from its recipe with the corridor length the area fit found (stored in
its JSON), which skips the fitting iterations; two worlds go through the full command line,
fitting included."""
import dataclasses
import filecmp
import json
import os

import pytest

from world_generator import world_bundle
from world_generator.area_fitting import build
from world_generator.bundled_worlds import RECIPES
from world_generator.generate_cli import main
from world_generator.generated_world import from_plan, generate

SUFFIXES = (".png", ".world", ".yaml", "_rooms.png", "_rooms.json")


def same_files(dir_a, dir_b, name):
    for suffix in SUFFIXES:
        a, b = os.path.join(dir_a, name + suffix), os.path.join(dir_b, name + suffix)
        assert filecmp.cmp(a, b, shallow=False), "%s differs from the committed file" % (name + suffix)


@pytest.mark.parametrize("name", list(RECIPES))
def test_recipe_rebuilds_the_committed_world(tmp_path, worlds_dir, name):
    area, seed, params, desc = RECIPES[name]
    with open(os.path.join(worlds_dir, name, name + "_rooms.json")) as f:
        doc = json.load(f)
    fitted = dataclasses.replace(params, length=doc["params"]["length"])
    assert dataclasses.asdict(fitted) == {k: tuple(v) if isinstance(v, list) else v
                                          for k, v in doc["params"].items()}, "recipe changed: regenerate"
    assert doc["seed"] == seed
    plan, raster, _ = build(fitted, seed)
    world = from_plan(name, plan, raster, {"target_area_m2": area})
    comment = "%s (class %s, seed %d): %s" % (name, params.complexity, seed, desc)
    world_bundle.write(str(tmp_path / name), world, comment=comment)
    same_files(str(tmp_path / name), os.path.join(worlds_dir, name), name)


@pytest.mark.parametrize("name", ["small", "env10"])
def test_command_line_regenerates_byte_identical_files(tmp_path, worlds_dir, name):
    assert main(["--bundled", name, "--worlds-dir", str(tmp_path)]) == 0
    same_files(str(tmp_path / name), os.path.join(worlds_dir, name), name)


def test_another_seed_gives_another_world():
    area, seed, params, _ = RECIPES["small"]
    a = generate("a", params, seed, area)
    b = generate("b", params, seed + 1, area)
    assert a.bitmap.shape != b.bitmap.shape or (a.bitmap != b.bitmap).any()
