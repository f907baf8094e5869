"""Statistics in the form of thesis Tables 6.12-6.15: mean ± std of the time and distance at
termination per world and strategy, gains of *with L* and ES over *without L*, each with a
significance test (Wilcoxon signed-rank on runs paired by seed, Welch's t-test on the unpaired
samples).

Termination values are what the thesis compares; they are not the primary comparison here, because
runs end at different coverage (paired_comparison compares at matched coverage). A time-limited run
enters at the limit, a lower bound of its true length (counted as `lower_bounds`), so no pair loses
a side; a crashed run has no meaningful end and is counted, not averaged."""
import math
import warnings
from dataclasses import dataclass, field

import numpy as np
from scipy import stats

from exploration_experiments.reports.paired_comparison import signed_rank_p

BASELINE = "nbv"                       # *without L* (thesis [13], doc/thesis_choices.md item 4)
COMPARED = ("layout", "layout_es")     # *with L*, *with L + ES*
COMPLETED = ("no_frontiers", "early_stop")
AT_LIMIT = ("time_limit",)            # in the means at the limit: a lower bound
LABELS = {"nbv": "without L", "layout": "with L", "layout_es": "with L + ES", "nbv_es": "without L + ES",
          "nearest": "nearest frontier", "nbv_exp": "nbv exp", "layout_gain": "nbv + room gain",
          "layout_room_first": "room first"}
METRICS = ("sim_time_s", "distance_m", "goal_failure_ratio")


def label(strategy):
    return LABELS.get(strategy, strategy)


def mean_std(values):
    """(mean, sample std) with NaN for what n cannot give (std needs two runs)."""
    values = [float(v) for v in values if v is not None and math.isfinite(float(v))]
    if not values:
        return float("nan"), float("nan")
    return float(np.mean(values)), (float(np.std(values, ddof=1)) if len(values) > 1 else float("nan"))


@dataclass
class CellStats:
    """One (world, strategy, alpha) cell: run counts by outcome and mean ± std over the completed and
    time-limited runs (the latter at the limit, a lower bound)."""
    world: str
    strategy: str
    alpha: float
    runs: int = 0
    completed: int = 0
    time_limit: int = 0
    crashed: int = 0
    early_stops: int = 0
    seeds: list = field(default_factory=list)
    mean: dict = field(default_factory=dict)
    std: dict = field(default_factory=dict)
    explored_pct_mean: float = float("nan")
    by_seed: dict = field(default_factory=dict)     # seed -> completed or time-limited row

    @property
    def lower_bounds(self):
        """Runs whose value in the means is a lower bound (time-limited)."""
        return self.time_limit


@dataclass
class Gain:
    """Relative gain (%) of a strategy over the baseline on one metric, positive = better (lower)."""
    metric: str
    gain_pct: float
    pairs: int
    wilcoxon_p: float
    welch_p: float


def cell_stats(rows):
    """{(world, strategy, alpha): CellStats} from summary.csv-like rows."""
    cells = {}
    for row in rows:
        key = (row["world"], row["strategy"], float(row["alpha"]))
        cell = cells.setdefault(key, CellStats(*key))
        cell.runs += 1
        cell.seeds.append(int(row["seed"]))
        termination = row["termination"]
        if termination in COMPLETED:
            cell.completed += 1
            cell.by_seed[int(row["seed"])] = row
            cell.early_stops += termination == "early_stop"
        elif termination in AT_LIMIT:
            cell.time_limit += 1
            cell.by_seed[int(row["seed"])] = row
        else:
            cell.crashed += 1
    for cell in cells.values():
        done = list(cell.by_seed.values())
        for metric in METRICS:
            cell.mean[metric], cell.std[metric] = mean_std([r[metric] for r in done])
        cell.explored_pct_mean = mean_std([r["explored_pct"] for r in done])[0]
        cell.seeds.sort()
    return cells


def _p_wilcoxon(a, b):
    """Two-sided signed-rank p of the paired differences (exact; paired_comparison.signed_rank_p)."""
    if len(a) < 1:
        return float("nan")
    return signed_rank_p(np.asarray(a, float) - np.asarray(b, float))


def _p_welch(a, b):
    if len(a) < 2 or len(b) < 2:
        return float("nan")
    if np.std(a) == 0 and np.std(b) == 0:
        return 1.0 if np.mean(a) == np.mean(b) else 0.0
    with warnings.catch_warnings():
        # Near-identical samples (e.g. a strategy that never fails) warn about precision; p stays valid.
        warnings.simplefilter("ignore", RuntimeWarning)
        return float(stats.ttest_ind(a, b, equal_var=False).pvalue)


def gain(base, other, metric):
    """Gain of `other` over `base` (CellStats of the same world and alpha) on `metric`."""
    b_mean, o_mean = base.mean[metric], other.mean[metric]
    if metric == "goal_failure_ratio":
        value = (b_mean - o_mean) * 100.0          # percentage points, as Table 6.12 compares ratios
    else:
        value = (b_mean - o_mean) / b_mean * 100.0 if b_mean else float("nan")
    seeds = sorted(set(base.by_seed) & set(other.by_seed))
    paired_b = [float(base.by_seed[s][metric]) for s in seeds]
    paired_o = [float(other.by_seed[s][metric]) for s in seeds]
    all_b = [float(r[metric]) for r in base.by_seed.values()]
    all_o = [float(r[metric]) for r in other.by_seed.values()]
    return Gain(metric, value, len(seeds), _p_wilcoxon(paired_b, paired_o), _p_welch(all_b, all_o))


def world_gains(cells, baseline=BASELINE, compared=COMPARED):
    """{(world, alpha, strategy): {metric: Gain}} for every compared strategy with a baseline cell."""
    out = {}
    for (world, strategy, alpha), cell in cells.items():
        if strategy not in compared:
            continue
        base = cells.get((world, baseline, alpha))
        if base is None or not base.by_seed or not cell.by_seed:
            continue
        out[(world, alpha, strategy)] = {metric: gain(base, cell, metric) for metric in METRICS}
    return out


@dataclass
class OverallGain:
    """Tables 6.13-6.15: averages over worlds, and one pooled paired test over every (world, seed)."""
    strategy: str
    alpha: float
    worlds: int
    mean_time: float          # mean over worlds of the per-world mean time
    mean_time_std: float      # mean over worlds of the per-world run-to-run std
    base_mean_time: float
    base_mean_time_std: float
    mean_gain_pct: float      # mean over worlds of the per-world time gain (Table 6.12 "Average")
    mean_distance_gain_pct: float
    mean_gfr: float
    mean_gfr_std: float
    base_mean_gfr: float
    base_mean_gfr_std: float
    pairs: int
    wilcoxon_p: float         # on relative time differences of all paired runs


def overall(cells, gains, strategy, alpha, baseline=BASELINE):
    worlds = sorted({w for (w, a, s) in gains if s == strategy and a == alpha})
    if not worlds:
        return None
    mine = [cells[(w, strategy, alpha)] for w in worlds]
    base = [cells[(w, baseline, alpha)] for w in worlds]
    rel_base, rel_mine = [], []
    for b, m in zip(base, mine):
        for seed in sorted(set(b.by_seed) & set(m.by_seed)):
            rel_base.append(1.0)
            rel_mine.append(float(m.by_seed[seed]["sim_time_s"]) / float(b.by_seed[seed]["sim_time_s"]))

    def avg(values):
        values = [v for v in values if math.isfinite(v)]
        return float(np.mean(values)) if values else float("nan")

    return OverallGain(
        strategy, alpha, len(worlds),
        avg([c.mean["sim_time_s"] for c in mine]), avg([c.std["sim_time_s"] for c in mine]),
        avg([c.mean["sim_time_s"] for c in base]), avg([c.std["sim_time_s"] for c in base]),
        avg([gains[(w, alpha, strategy)]["sim_time_s"].gain_pct for w in worlds]),
        avg([gains[(w, alpha, strategy)]["distance_m"].gain_pct for w in worlds]),
        avg([c.mean["goal_failure_ratio"] for c in mine]), avg([c.std["goal_failure_ratio"] for c in mine]),
        avg([c.mean["goal_failure_ratio"] for c in base]), avg([c.std["goal_failure_ratio"] for c in base]),
        len(rel_mine), _p_wilcoxon(rel_base, rel_mine))
