"""Early stop scored at matched coverage (thesis §4.4, §6.5.1; doc/matched_coverage.md).

An early stop is worth it when it ends before the compared strategy would have reached the same
coverage, and leaves little unexplored. Per pair (same world, seed, α) of an ES run and a run of
the compared strategy:

- ratio = ES end time / the time the compared run first reached the ES run's final coverage
  (< 1: stopping saved time). A compared run that never got that far enters at its own end: a
  lower bound when it was cut (time limit, crash), its whole exploration when it ended by itself;
  both are counted;
- area missed = (100 − final explored %) of the reachable free area, in m² and %.

The same score applies to a *virtual* stop: the first request of a *with L* run at which the
layout's early-stop rule held (summary.json `layout_early_stop_first`), which is the thesis's
Fig. 6.40 (the ES rule evaluated along a *with L* run).
"""
import math
from dataclasses import dataclass, field

import numpy as np

from exploration_experiments.reports import coverage_levels
from exploration_experiments.reports import paired_comparison


@dataclass(frozen=True)
class StopPair:
    world: str
    seed: int
    stop_time_s: float
    stop_pct: float
    fired: bool                          # the rule fired (an early stop), not exploration complete / cut
    baseline: coverage_levels.Observation  # the compared run's time to stop_pct
    end_time_s: float                    # the stopping run's own end (= stop_time_s for ES runs)

    @property
    def ratio(self):
        b = self.baseline.value
        return self.stop_time_s / b if b > 0 else math.inf


@dataclass
class StopScore:
    world: str                 # a world key or "all"
    strategy: str              # the ES strategy, or "<strategy> (ES rule)" for virtual stops
    baseline: str
    alpha: float
    pairs: int
    fired: int
    baseline_censored: int
    baseline_never: int
    stopped_first: int         # pairs with ratio < 1
    median_ratio: float
    ci_low: float
    ci_high: float
    p_value: float
    mean_stop_pct: float
    mean_missed_pct: float
    max_missed_pct: float
    mean_missed_m2: float      # NaN when the reachable area is unknown
    median_own_end_ratio: float  # stop time / the stopping run's own end (1 for ES runs)
    stop_pcts: list = field(default_factory=list)


def time_to(series, pct, baseline_row):
    """Observation of the compared run's time to `pct` % from its timeseries rows.

    A compared run that ended by itself below `pct` is taken at its own end (kind NEVER: it never
    got as far as the stop): the stop mapped more than that run ever did, so comparing with the
    whole run is the conservative choice (a ratio of 0 would reward a difference of 0.01 %)."""
    hit = coverage_levels.first_reach(series, pct)
    if hit is not None:
        return coverage_levels.Observation(hit[0], coverage_levels.EXACT)
    kind = coverage_levels.NEVER if coverage_levels.reached_end(baseline_row.get("termination")) \
        else coverage_levels.CENSORED
    return coverage_levels.Observation(float(baseline_row.get("sim_time_s") or 0.0), kind)


def es_stop(row):
    """(time, explored %, fired) of an ES run's own end."""
    return float(row["sim_time_s"]), float(row["explored_pct"]), row["termination"] == "early_stop"


def virtual_stop(row):
    """(time, explored %, True) where the ES rule first held along a run, or None when it never did
    (or the run predates the record): summary.json `layout_early_stop_first`."""
    first = row.get("layout_early_stop_first")
    if not isinstance(first, dict) or first.get("sim_time_s") is None:
        return None
    return float(first["sim_time_s"]), float(first["explored_pct"]), True


def stop_pairs(stop_rows, baseline_rows, series, stop_of):
    """StopPairs of the runs in stop_rows (with a stop per stop_of) and the same-seed baseline run.

    `series` maps a row's episode_dir to its timeseries rows.
    """
    by_key = {(r["world"], int(r["seed"])): r for r in baseline_rows}
    pairs = []
    for row in sorted(stop_rows, key=lambda r: (r["world"], int(r["seed"]))):
        other = by_key.get((row["world"], int(row["seed"])))
        stop = stop_of(row)
        if other is None or stop is None:
            continue
        time_s, pct, fired = stop
        pairs.append(StopPair(row["world"], int(row["seed"]), time_s, pct, fired,
                              time_to(series.get(other["episode_dir"], []), pct, other), float(row["sim_time_s"])))
    return pairs


def score(pairs, world, strategy, baseline, alpha, areas=None):
    areas = areas or {}
    ratios = [p.ratio for p in pairs]
    missed = [100.0 - p.stop_pct for p in pairs]
    missed_m2 = [m / 100.0 * areas[p.world] for p, m in zip(pairs, missed) if p.world in areas]
    low, high = paired_comparison.bootstrap_median_ci(ratios)
    return StopScore(
        world=world, strategy=strategy, baseline=baseline, alpha=float(alpha), pairs=len(pairs),
        fired=sum(p.fired for p in pairs),
        baseline_censored=sum(p.baseline.kind == coverage_levels.CENSORED for p in pairs),
        baseline_never=sum(p.baseline.kind == coverage_levels.NEVER for p in pairs),
        stopped_first=sum(r < 1.0 for r in ratios),
        median_ratio=float(np.median(ratios)) if ratios else float("nan"), ci_low=low, ci_high=high,
        p_value=paired_comparison.wilcoxon_p(ratios),
        mean_stop_pct=float(np.mean([p.stop_pct for p in pairs])) if pairs else float("nan"),
        mean_missed_pct=float(np.mean(missed)) if missed else float("nan"),
        max_missed_pct=float(np.max(missed)) if missed else float("nan"),
        mean_missed_m2=float(np.mean(missed_m2)) if missed_m2 and len(missed_m2) == len(pairs) else float("nan"),
        median_own_end_ratio=float(np.median([p.stop_time_s / p.end_time_s if p.end_time_s > 0 else 1.0
                                              for p in pairs])) if pairs else float("nan"),
        stop_pcts=[p.stop_pct for p in pairs])


def es_contrasts(strategies):
    """(stopping strategy, baseline, virtual) triples: every ES strategy against its own non-ES
    strategy, nbv and nearest; the ES rule along `layout` runs against nbv and nearest (against
    the run itself the ratio would be 1 by construction; its saving is median_own_end_ratio)."""
    present = set(strategies)
    out = []
    for s in sorted(present):
        if s.endswith("_es"):
            for b in (s[:-3], "nbv", "nearest"):
                if b in present and b != s and (s, b, False) not in out:
                    out.append((s, b, False))
    for b in ("nbv", "nearest"):
        if "layout" in present and b in present:
            out.append(("layout", b, True))
    return out


def scores(rows, series, areas=None):
    """Every StopScore per world and pooled ("all"), for each α and contrast of es_contrasts."""
    out = []
    for alpha in sorted({float(r["alpha"]) for r in rows}):
        at_alpha = [r for r in rows if float(r["alpha"]) == alpha]
        worlds = sorted({r["world"] for r in at_alpha})
        for strategy, baseline, virtual in es_contrasts({r["strategy"] for r in at_alpha}):
            stop_of = virtual_stop if virtual else es_stop
            name = strategy + (" (ES rule)" if virtual else "")
            pooled = []
            for world in worlds:
                pairs = stop_pairs([r for r in at_alpha if r["strategy"] == strategy and r["world"] == world],
                                   [r for r in at_alpha if r["strategy"] == baseline and r["world"] == world],
                                   series, stop_of)
                if pairs:
                    out.append(score(pairs, world, name, baseline, alpha, areas))
                    pooled += pairs
            if pooled:
                out.append(score(pooled, "all", name, baseline, alpha, areas))
    return out
