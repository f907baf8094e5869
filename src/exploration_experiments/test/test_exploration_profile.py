"""The runner reads Eq. 4.3's floor from the profile the episode ran, not from a hard-coded name."""
import pytest

from exploration_experiments.episodes.exploration_profile import gain_floor, profile_name


def write_profile(root, name, text):
    folder = root / name
    folder.mkdir()
    (folder / "exploration.yaml").write_text(text)


def test_the_last_profile_argument_names_the_profile():
    assert profile_name([]) == "default"
    assert profile_name(["goal_clearance:=0", "profile:=thesis"]) == "thesis"
    assert profile_name(["profile:=thesis", "profile:=mine"]) == "mine"
    assert profile_name(["profile_extra:=x"]) == "default"


def test_the_floor_comes_from_the_profiles_yaml(tmp_path):
    write_profile(tmp_path, "default", "gain_normalization_floor: 10.0\n")
    write_profile(tmp_path, "flat", "gain_normalization_floor: 2.5   # m^2\nalpha: 0.5\n")
    write_profile(tmp_path, "silent", "frontier_min_size: 0.3\n")
    assert gain_floor([], str(tmp_path)) == 10.0
    assert gain_floor(["profile:=flat"], str(tmp_path)) == 2.5
    assert gain_floor(["profile:=silent"], str(tmp_path)) == 10.0  # the node's own default


def test_the_committed_profiles():
    assert gain_floor(["profile:=thesis"]) == 0.0
    assert gain_floor([]) == 10.0


def test_a_missing_or_broken_profile_is_one_clear_error(tmp_path):
    write_profile(tmp_path, "broken", "gain_normalization_floor: [1,\n")
    with pytest.raises(ValueError, match="'nope'.*cannot read"):
        gain_floor(["profile:=nope"], str(tmp_path))
    with pytest.raises(ValueError, match="'broken'.*not valid YAML"):
        gain_floor(["profile:=broken"], str(tmp_path))
