"""Thesis §6.5.1: the time saved by stopping a run by hand once it has mapped L % of the building
(the thesis estimates ~50 % at 90 % explored and ~38 % at 95 %), per strategy.

A run is stopped at min(time to L, its own end). The saving is 1 − stop / reference, against the
run's own end ("own") and against the end of the same-seed *without L* run ("vs nbv"). A run cut by
the time limit or a crash has an end that is a lower bound of its full length, so its saving is a
lower bound too: such runs are counted, not dropped.
"""
from dataclasses import dataclass

import numpy as np

from exploration_experiments.reports import coverage_levels

MANUAL_LEVELS = (90.0, 95.0)


@dataclass
class ManualStop:
    strategy: str
    alpha: float
    level: float
    runs: int
    unreached: int          # runs that ended (or were cut) below the level: no saving
    censored: int           # runs whose end is a lower bound (time limit, crash)
    mean_saving_own: float
    median_saving_own: float
    vs_nbv_pairs: int
    mean_saving_vs_nbv: float
    median_saving_vs_nbv: float


def stop_time(row, level):
    t = row.get(coverage_levels.column("time", level))
    end = float(row["sim_time_s"])
    return (min(float(t), end), True) if t not in (None, "") else (end, False)


def _saving(stop, reference):
    return 1.0 - stop / reference if reference > 0 else 0.0


def _stats(values):
    if not values:
        return float("nan"), float("nan")
    return float(np.mean(values)), float(np.median(values))


def manual_stops(rows, levels=MANUAL_LEVELS):
    out = []
    for alpha in sorted({float(r["alpha"]) for r in rows}):
        at_alpha = [r for r in rows if float(r["alpha"]) == alpha]
        nbv = {(r["world"], int(r["seed"])): r for r in at_alpha if r["strategy"] == "nbv"}
        strategies = sorted({r["strategy"] for r in at_alpha})
        for strategy in strategies:
            mine = [r for r in at_alpha if r["strategy"] == strategy]
            for level in levels:
                own, versus, unreached = [], [], 0
                for row in mine:
                    stop, reached = stop_time(row, level)
                    unreached += not reached
                    own.append(_saving(stop, float(row["sim_time_s"])))
                    base = nbv.get((row["world"], int(row["seed"])))
                    if base is not None:
                        versus.append(_saving(stop, float(base["sim_time_s"])))
                mean_own, median_own = _stats(own)
                mean_vs, median_vs = _stats(versus)
                out.append(ManualStop(strategy, alpha, float(level), len(mine), unreached,
                                      sum(coverage_levels.censored(r["termination"]) for r in mine),
                                      mean_own, median_own, len(versus), mean_vs, median_vs))
    return out

