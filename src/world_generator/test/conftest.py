"""Test set-up: import the module from this source tree, and locate the repository's worlds/."""
import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "src"))
WORLDS_DIR = os.path.abspath(os.path.join(HERE, "..", "..", "..", "worlds"))


@pytest.fixture(scope="session")
def worlds_dir():
    return WORLDS_DIR


@pytest.fixture(scope="session")
def small_world(tmp_path_factory):
    """A freshly generated copy of the bundled 'small' world, to break in tests."""
    from world_generator import world_bundle
    from world_generator.bundled_worlds import RECIPES
    from world_generator.generated_world import generate
    area, seed, params, _ = RECIPES["small"]
    world = generate("small", params, seed, area)
    out = tmp_path_factory.mktemp("small")
    world_bundle.write(str(out / "small"), world)
    return str(out / "small")
