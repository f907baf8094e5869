"""Wall-time estimate printed before a sweep: calibrated on finished episodes, else a prior."""
import pytest

from exploration_experiments.episodes.episode_matrix import Episode
from exploration_experiments.episodes.wall_time_estimate import SIM_SECONDS_PER_M2, SIM_SPEEDUP, STARTUP_S, estimate, format_duration


def _ep(world, strategy, seed=0):
    return Episode(world, "/%s.world" % world, strategy, 0.5, seed)


def test_prior_then_calibration_from_finished_episodes():
    areas = {"a": 100.0, "b": 400.0}
    pending = [_ep("a", "nbv"), _ep("b", "nbv")]
    prior = estimate(pending, [], areas, jobs=1)
    assert prior.total_s == pytest.approx(2 * STARTUP_S + SIM_SECONDS_PER_M2 * 500 / SIM_SPEEDUP)
    assert prior.basis.startswith("prior")
    finished = [{"world": "a", "strategy": "nbv", "wall_time_s": 50.0, "termination": "no_frontiers"},
                {"world": "a", "strategy": "layout", "wall_time_s": 100.0, "termination": "no_frontiers"},
                {"world": "a", "strategy": "nbv", "wall_time_s": 999.0, "termination": "crashed"}]
    guess = estimate(pending + [_ep("b", "layout"), _ep("b", "nearest")], finished, areas, jobs=2)
    assert guess.per_episode_s["a/nbv/a0.5/s0"] == 50.0            # same cell
    assert guess.per_episode_s["b/nbv/a0.5/s0"] == 200.0           # same strategy, 4x the area
    assert guess.per_episode_s["b/layout/a0.5/s0"] == 400.0
    assert guess.per_episode_s["b/nearest/a0.5/s0"] == 300.0       # any strategy, scaled by area
    assert guess.total_s == pytest.approx((50 + 200 + 400 + 300) / 2)
    assert estimate(pending, [], areas, jobs=1, cap_s=18.0).total_s == 36.0      # both priors above the cap
    assert format_duration(3725.4) == "1:02:05"
