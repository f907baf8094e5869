"""compare_runs pairs the runs of two results folders by (world, seed) at matched coverage, keeps
cut and never-reached runs, and says when the folders come from different code revisions."""
import json
import math
import os

import pytest

from exploration_experiments.reports import folder_comparison as fc
from synthetic_results import write_episode


def folder(tmp_path, name, strategy, scale, revision, seeds=range(4), worlds=("w1", "w2"), alpha=0.5, **kw):
    out = str(tmp_path / name)
    for world in worlds:
        for seed in seeds:
            write_episode(out, world, strategy, alpha, seed, scale * (1000 + 50 * seed), scale * 100, **kw)
    with open(os.path.join(out, fc.INVOCATIONS_FILE), "w") as handle:
        handle.write(json.dumps({"revision": revision}) + "\n")
    return out


def test_a_uniformly_faster_variant_pairs_by_world_and_seed(tmp_path):
    a = folder(tmp_path, "euclid", "nbv", 0.8, "aaa111")
    b = folder(tmp_path, "path", "nbv", 1.0, "aaa111", seeds=range(6))  # seeds 4, 5 have no partner
    rows_a, _ = fc.load(a, (90.0,))
    rows_b, _ = fc.load(b, (90.0,))
    items = fc.compare_runs(rows_a, rows_b, (90.0,), measures=("time",))
    pooled = [c for c in items if c.world == "all"]
    assert len(pooled) == 1 and pooled[0].pairs == 8 and pooled[0].a_faster == 8
    assert pooled[0].median_ratio == pytest.approx(0.8, abs=0.01)
    assert pooled[0].p_value < 0.01
    assert {c.world for c in items} == {"w1", "w2", "all"}


def test_a_run_that_ended_below_the_level_loses_its_pair(tmp_path):
    a = folder(tmp_path, "a", "layout_es", 0.5, "r1", termination="early_stop", final_pct=97.0)
    b = folder(tmp_path, "b", "nbv", 1.0, "r1")
    items = fc.compare_runs(fc.load(a, (99.0,))[0], fc.load(b, (99.0,))[0], (99.0,), measures=("time",))
    pooled = [c for c in items if c.world == "all"][0]
    assert pooled.never_a == 8 and math.isinf(pooled.median_ratio)


def test_selections_and_their_errors(tmp_path):
    mixed = folder(tmp_path, "mixed", "nbv", 1.0, "r1")
    folder(tmp_path, "mixed", "layout", 1.0, "r2")
    assert fc.parse_selection("D:nbv:0.3") == ("D", "nbv", 0.3)
    assert fc.parse_selection("D") == ("D", None, None)
    with pytest.raises(fc.SelectionError, match="name one"):
        fc.load(mixed, (90.0,))
    rows, name = fc.load(mixed + ":layout", (90.0,))
    assert {r["strategy"] for r in rows} == {"layout"} and "layout" in name
    with pytest.raises(fc.SelectionError, match="no runs"):
        fc.load(mixed + ":nearest", (90.0,))
    with pytest.raises(fc.SelectionError, match="not a results folder"):
        fc.load(str(tmp_path / "nowhere"), (90.0,))
    with pytest.raises(fc.SelectionError, match="α must be a number"):
        fc.parse_selection("D:nbv:half")


def test_the_command_prints_revisions_and_flags_a_mix(tmp_path, capsys):
    a = folder(tmp_path, "a", "nbv", 0.9, "r1")
    b = folder(tmp_path, "b", "nbv", 1.0, "r2")
    assert fc.main(["--a", a, "--b", b, "--levels", "90", "--pooled-only"]) == 0
    out = capsys.readouterr().out
    assert "revisions r1" in out and "revisions r2" in out and "more than one code revision" in out
    assert out.count("| all |") == 2  # time and distance, pooled only
    assert fc.main(["--a", a, "--b", str(tmp_path / "none")]) == 2
    assert "not a results folder" in capsys.readouterr().err
