"""The generator is deterministic: regenerating the bundled worlds gives the committed files."""
import filecmp
import os

import pytest

from world_generator.bundled_worlds import RECIPES
from world_generator.generate_cli import main

SUFFIXES = (".png", ".world", ".yaml", "_rooms.png", "_rooms.json")


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    out = tmp_path_factory.mktemp("regen")
    assert main(["--bundled", "all", "--worlds-dir", str(out)]) == 0
    return str(out)


@pytest.mark.parametrize("name", list(RECIPES))
def test_regenerated_world_is_byte_identical(regenerated, worlds_dir, name):
    for suffix in SUFFIXES:
        a = os.path.join(regenerated, name, name + suffix)
        b = os.path.join(worlds_dir, name, name + suffix)
        assert filecmp.cmp(a, b, shallow=False), "%s differs from the committed file" % (name + suffix)


def test_another_seed_gives_another_world(tmp_path):
    area, seed, params, _ = RECIPES["small"]
    from world_generator.generated_world import generate
    a = generate("a", params, seed, area)
    b = generate("b", params, seed + 1, area)
    assert a.bitmap.shape != b.bitmap.shape or (a.bitmap != b.bitmap).any()
