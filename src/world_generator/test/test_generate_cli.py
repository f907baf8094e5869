import json
import os

from world_generator import world_bundle
from world_generator.generate_cli import main
from world_generator.world_validation import validate


def test_custom_world_with_every_option(tmp_path):
    rc = main(["--name", "custom", "--class", "high", "--shape", "T", "--seed", "4", "--area", "600",
               "--rows", "2,1", "--halls", "1", "--nonconvex", "1", "--oblique", "0.3", "--chamfers", "1",
               "--rotate", "10", "--out", str(tmp_path)])
    assert rc == 0
    world = world_bundle.read(str(tmp_path / "custom"))
    assert validate(world, 600.0) == []
    with open(tmp_path / "custom" / "custom_rooms.json") as f:
        doc = json.load(f)
    assert doc["world"] == "custom" and doc["class"] == "high" and doc["seed"] == 4
    assert {"id", "kind", "polygon", "area_m2"} <= set(doc["rooms"][0])
    assert os.path.getsize(tmp_path / "custom" / "custom_preview.png") > 1000


def test_bad_arguments_give_a_non_zero_status(tmp_path, capsys):
    assert main(["--bundled", "nowhere", "--worlds-dir", str(tmp_path)]) == 2
    assert "unknown bundled world" in capsys.readouterr().err
    assert main(["--name", "x", "--rows", "a,b", "--out", str(tmp_path)]) == 2
    assert not os.path.exists(tmp_path / "x")
