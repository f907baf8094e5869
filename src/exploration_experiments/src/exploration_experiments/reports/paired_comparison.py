"""Paired comparison of two strategies at matched coverage (doc/matched_coverage.md).

Runs pair by (world, seed). Per pair the effect is the ratio a / b of the time (or distance) to a
coverage level, < 1 when `a` is faster. No pair is dropped:
- a censored side (time limit or crash before the level) enters at its end value, a lower bound,
  and is counted in censored_a / censored_b;
- a side that ended by itself below the level never gets there: its value is +inf, so it loses the
  pair (both never: a tie, ratio 1), counted in never_a / never_b.

Estimates: the median ratio with a 95 % percentile-bootstrap interval over pairs, and the mean
ratio (inf when a side never got there). Test: two-sided Wilcoxon signed-rank test on the log
ratios, zeros kept (Pratt's "zsplit"), p from the exact permutation distribution; infinite log
ratios rank beyond every finite one, which is exactly their order, so the statistic is defined.
"""
import csv
import math
from dataclasses import dataclass

import numpy as np
from scipy import stats

from exploration_experiments.reports import coverage_levels as levels_mod

BOOTSTRAP_SAMPLES = 4000
BOOTSTRAP_SEED = 20261218          # fixed: the report is a function of the data
TEST_NAME = "wilcoxon_signed_rank_log_ratio"


@dataclass(frozen=True)
class Pair:
    world: str
    seed: int
    a: levels_mod.Observation
    b: levels_mod.Observation

    @property
    def ratio(self):
        a, b = self.a.value, self.b.value
        if math.isinf(a) and math.isinf(b):
            return 1.0
        if math.isinf(a):
            return math.inf
        if math.isinf(b):
            return 0.0
        if b <= 0.0:
            return 1.0 if a <= 0.0 else math.inf
        return a / b


@dataclass
class Comparison:
    world: str            # a world key, or "all" for pooled rows
    level: float
    measure: str          # "time" or "distance"
    strategy_a: str
    strategy_b: str
    pairs: int
    censored_a: int
    censored_b: int
    never_a: int
    never_b: int
    a_faster: int         # pairs with ratio < 1
    median_ratio: float
    mean_ratio: float
    ci_low: float
    ci_high: float
    p_value: float
    alpha: float = 0.5
    test: str = TEST_NAME


def make_pairs(rows_a, rows_b, measure, level):
    """Pairs of the runs of a and b that share (world, seed); rows are summary.csv-like dicts."""
    by_key = {(r["world"], int(r["seed"])): r for r in rows_b}
    pairs = []
    for row in sorted(rows_a, key=lambda r: (r["world"], int(r["seed"]))):
        other = by_key.get((row["world"], int(row["seed"])))
        if other is not None:
            pairs.append(Pair(row["world"], int(row["seed"]), levels_mod.observe(row, measure, level),
                              levels_mod.observe(other, measure, level)))
    return pairs


def _finite_log_ratios(ratios):
    """log ratios with -inf / +inf replaced by values beyond every finite one (same ranks)."""
    logs = np.array([math.log(r) if 0.0 < r < math.inf else (math.inf if r == math.inf else -math.inf)
                     for r in ratios], float)
    finite = np.abs(logs[np.isfinite(logs)])
    big = (finite.max() if finite.size else 0.0) * 2.0 + 1.0
    return np.where(np.isposinf(logs), big, np.where(np.isneginf(logs), -big, logs))


EXACT_MAX_PAIRS = 20          # 2^20 sign patterns; beyond, a seeded Monte Carlo over sign flips
MONTE_CARLO_FLIPS = 200000


def signed_rank_p(differences, seed=BOOTSTRAP_SEED):
    """Two-sided p of the Wilcoxon signed-rank statistic from its permutation distribution.

    Ranks of |d| (ties averaged); a zero difference adds half its rank to each side (Pratt's
    zsplit), so no pair is dropped. Under H0 every non-zero difference has either sign with equal
    chance: all 2^n sign patterns are enumerated up to EXACT_MAX_PAIRS pairs (an exact p, also with
    ties and zeros, where scipy falls back to a normal approximation), else MONTE_CARLO_FLIPS seeded
    random patterns."""
    d = np.asarray(differences, float)
    if not d.size:
        return float("nan")
    ranks = stats.rankdata(np.abs(d))
    zero = d == 0.0
    if zero.all():
        return 1.0
    centre = ranks.sum() / 2.0
    observed = ranks[d > 0].sum() + 0.5 * ranks[zero].sum()
    free = ranks[~zero]
    if free.size <= EXACT_MAX_PAIRS:
        patterns = (np.arange(2 ** free.size)[:, None] >> np.arange(free.size)[None, :]) & 1
    else:
        patterns = np.random.default_rng(seed).integers(0, 2, size=(MONTE_CARLO_FLIPS, free.size))
    statistic = patterns @ free + 0.5 * ranks[zero].sum()
    return float(np.mean(np.abs(statistic - centre) >= abs(observed - centre) - 1e-9))


def wilcoxon_p(ratios):
    """Two-sided signed-rank p of the log ratios against 0; NaN for no pair, 1 when all tie."""
    if not len(ratios):
        return float("nan")
    return signed_rank_p(_finite_log_ratios(ratios))


def bootstrap_median_ci(ratios, samples=BOOTSTRAP_SAMPLES, seed=BOOTSTRAP_SEED):
    """95 % percentile interval of the median ratio, resampling pairs; (nan, nan) without pairs."""
    values = np.asarray(ratios, float)
    if not values.size:
        return float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    picks = rng.integers(0, values.size, size=(samples, values.size))
    medians = np.sort(np.median(values[picks], axis=1))   # inf sorts last, as it should
    low = medians[int(math.floor(0.025 * (samples - 1)))]
    high = medians[int(math.ceil(0.975 * (samples - 1)))]
    return float(low), float(high)


def compare(pairs, world, level, measure, strategy_a, strategy_b, alpha=0.5):
    ratios = [p.ratio for p in pairs]
    low, high = bootstrap_median_ci(ratios)
    mean = float(np.mean(ratios)) if ratios else float("nan")
    return Comparison(
        world=world, level=float(level), measure=measure, strategy_a=strategy_a, strategy_b=strategy_b,
        pairs=len(pairs),
        censored_a=sum(p.a.kind == levels_mod.CENSORED for p in pairs),
        censored_b=sum(p.b.kind == levels_mod.CENSORED for p in pairs),
        never_a=sum(p.a.kind == levels_mod.NEVER for p in pairs),
        never_b=sum(p.b.kind == levels_mod.NEVER for p in pairs),
        a_faster=sum(r < 1.0 for r in ratios),
        median_ratio=float(np.median(ratios)) if ratios else float("nan"),
        mean_ratio=mean, ci_low=low, ci_high=high, p_value=wilcoxon_p(ratios), alpha=float(alpha))


def default_contrasts(strategies):
    """(a, b) pairs to compare: the thesis's (with L, ES and nbv_es against without L), ES against
    its own non-ES strategy, the room-first rule against the same gain without it, and every strategy
    against `nearest`, the baseline users know, and against `nbv`."""
    present = set(strategies)
    wanted = [("layout", "nbv"), ("layout_es", "nbv"), ("nbv_es", "nbv"), ("layout_es", "layout"),
              ("nbv_exp", "nbv"), ("layout_room_first", "layout_gain")]
    wanted += [(s, "nearest") for s in strategies if s != "nearest"]
    wanted += [(s, "nbv") for s in strategies if s not in ("nbv", "nearest")]
    out = []
    for a, b in wanted:
        if a in present and b in present and (a, b) not in out:
            out.append((a, b))
    return out


def comparisons(rows, levels, contrasts=None, measures=levels_mod.MEASURES):
    """Every Comparison per world and pooled ("all") for each α, contrast, level and measure.

    `rows` are summary.csv-like dicts with the level columns; pairs are formed within one α.
    """
    out = []
    for alpha in sorted({float(r["alpha"]) for r in rows}):
        at_alpha = [r for r in rows if float(r["alpha"]) == alpha]
        strategies = ordered_strategies({r["strategy"] for r in at_alpha})
        worlds = sorted({r["world"] for r in at_alpha})
        for a, b in (contrasts or default_contrasts(strategies)):
            rows_a = [r for r in at_alpha if r["strategy"] == a]
            rows_b = [r for r in at_alpha if r["strategy"] == b]
            out += per_world_and_pooled(rows_a, rows_b, worlds, levels, measures, a, b, alpha)
    return out


def per_world_and_pooled(rows_a, rows_b, worlds, levels, measures, strategy_a, strategy_b, alpha=0.5):
    """Comparisons of runs a against runs b per world and pooled over `worlds` ("all"), for each
    measure and level; rows pair by (world, seed)."""
    out = []
    for measure in measures:
        for level in levels:
            pooled = []
            for world in worlds:
                pairs = make_pairs([r for r in rows_a if r["world"] == world],
                                   [r for r in rows_b if r["world"] == world], measure, level)
                if pairs:
                    out.append(compare(pairs, world, level, measure, strategy_a, strategy_b, alpha))
                    pooled += pairs
            if pooled:
                out.append(compare(pooled, "all", level, measure, strategy_a, strategy_b, alpha))
    return out


def ordered_strategies(strategies):
    """The report's order: the thesis's strategies first, then the others by name."""
    known = ["nbv", "layout", "layout_es", "nbv_es", "nearest", "nbv_exp"]
    return [s for s in known if s in strategies] + sorted(s for s in strategies if s not in known)


CSV_COLUMNS = ("world", "level", "measure", "strategy_a", "strategy_b", "pairs", "censored_a", "censored_b",
               "never_a", "never_b", "a_faster", "median_ratio", "mean_ratio", "ci_low", "ci_high", "p_value",
               "test", "alpha")


def format_value(value):
    if isinstance(value, float):
        return "" if math.isnan(value) else ("inf" if math.isinf(value) else "%.6g" % value)
    return value


def write_csv(items, path):
    """DIR/comparison.csv (doc/interfaces.md), one row per Comparison; pooled rows have world `all`."""
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(CSV_COLUMNS)
        for item in items:
            writer.writerow([levels_mod.level_name(item.level) if name == "level" else format_value(getattr(item, name))
                             for name in CSV_COLUMNS])
