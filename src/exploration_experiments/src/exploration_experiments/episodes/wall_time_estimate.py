"""Estimated wall time of a sweep, printed before it starts.

Per episode: the mean wall time of finished episodes of the same world and strategy in DIR,
else scaled by free area from finished episodes of the same strategy (layout strategies cost more
wall time than nbv: the analyzer runs while simulated time is paused), else of the same world,
else scaled from any finished episode by free area, else a prior:
simulated time ≈ SIM_SECONDS_PER_M2 × free area, run SIM_SPEEDUP times faster than real time, plus
start-up. Episodes share `jobs` slots. The prior is measured, not the thesis's (its Tables 6.1/6.12 give
1.2-1.7 s/m², and with them a first 30-episode sweep was estimated at 4:00 for 0:38 taken): the ten env
worlds with nbv, nearest and nbv_exp, seed 0, lockstep at real_time_factor 0, 2 jobs on this 2-core machine
(doc/measurements/2026-12-18-layout-exp.md of partial_map): 0.65 simulated s per m² (0.26-1.19), and
11.5-12.9 simulated s per wall second (each strategy's total over its episodes).
"""
from dataclasses import dataclass

SIM_SECONDS_PER_M2 = 0.65
SIM_SPEEDUP = 12.0          # simulated seconds per wall second of a whole episode (prior only)
STARTUP_S = 15.0


@dataclass
class Estimate:
    total_s: float
    per_episode_s: dict
    basis: str


def estimate(pending, finished_summaries, free_area_m2, jobs, cap_s=None):
    """`pending` episodes, `finished_summaries` dicts in DIR, `free_area_m2` {world: m²}."""
    by_cell, by_world, per_m2, per_m2_strategy = {}, {}, [], {}
    for s in finished_summaries:
        wall = s.get("wall_time_s")
        if not wall or s.get("termination") == "crashed":
            continue
        by_cell.setdefault((s["world"], s["strategy"]), []).append(wall)
        by_world.setdefault(s["world"], []).append(wall)
        area = free_area_m2.get(s["world"])
        if area:
            per_m2.append(wall / area)
            per_m2_strategy.setdefault(s["strategy"], []).append(wall / area)
    per_episode, bases = {}, set()
    for episode in pending:
        area = free_area_m2.get(episode.world) or 1000.0
        if (episode.world, episode.strategy) in by_cell:
            value, basis = mean(by_cell[(episode.world, episode.strategy)]), "finished episodes of the same cell"
        elif episode.strategy in per_m2_strategy:
            value = mean(per_m2_strategy[episode.strategy]) * area
            basis = "finished episodes of the same strategy scaled by free area"
        elif episode.world in by_world:
            value, basis = mean(by_world[episode.world]), "finished episodes of the same world"
        elif per_m2:
            value, basis = mean(per_m2) * area, "finished episodes scaled by free area"
        else:
            value = STARTUP_S + SIM_SECONDS_PER_M2 * area / SIM_SPEEDUP
            basis = "prior: %.1f sim s/m² at %.0fx real time + %.0f s start-up" % (
                SIM_SECONDS_PER_M2, SIM_SPEEDUP, STARTUP_S)
        if cap_s:
            value = min(value, cap_s)
        per_episode[episode.key] = value
        bases.add(basis)
    total = sum(per_episode.values()) / max(1, min(jobs, len(pending) or 1))
    return Estimate(total, per_episode, "; ".join(sorted(bases)) or "nothing to run")


def mean(values):
    return sum(values) / len(values)


def format_duration(seconds):
    seconds = int(round(seconds))
    return "%d:%02d:%02d" % (seconds // 3600, seconds % 3600 // 60, seconds % 60)
