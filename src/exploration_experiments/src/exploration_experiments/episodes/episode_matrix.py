"""The experiment matrix (thesis §6.3): worlds x strategies x alpha values x seeds, and episode keys.

An episode is identified by (world, strategy, alpha, seed); its results live in
DIR/episodes/<world>/<strategy>/a<alpha>/s<seed>/ (doc/interfaces.md), so a sweep can be
interrupted and resumed, and strategies run on the same seeds can be paired.
"""
import itertools
import os
from dataclasses import dataclass


def format_alpha(alpha):
    """Shortest stable text for an alpha value: 0.5 -> '0.5', 1.0 -> '1', 0.25 -> '0.25'."""
    text = "%.6g" % float(alpha)
    return "0" if text in ("-0", "0") else text


@dataclass(frozen=True)
class Episode:
    """One exploration run; `world` is the world key (bundled name or file stem), `world_path` its file."""

    world: str
    world_path: str
    strategy: str
    alpha: float
    seed: int

    @property
    def key(self):
        return "%s/%s/a%s/s%d" % (self.world, self.strategy, format_alpha(self.alpha), self.seed)

    def directory(self, out_dir):
        return os.path.join(out_dir, "episodes", self.world, self.strategy,
                            "a" + format_alpha(self.alpha), "s%d" % self.seed)


def seeds_for(runs, first_seed):
    """Runs use consecutive seeds, the same for every strategy, so results pair by seed."""
    if runs < 1:
        raise ValueError("--runs must be at least 1 (got %d)" % runs)
    return list(range(first_seed, first_seed + runs))


def build_matrix(worlds, strategies, alphas, runs, first_seed):
    """All episodes, world-major so a world's strategies finish close together.

    `worlds` is a list of (key, path) pairs from world_resolution.resolve_world.
    """
    if not worlds:
        raise ValueError("no world given")
    if not strategies:
        raise ValueError("no strategy given")
    if not alphas:
        raise ValueError("no alpha given")
    keys = [key for key, _ in worlds]
    paths = [path for _, path in worlds]
    if len(set(paths)) != len(paths):
        raise ValueError("the world %r is given twice" % next(k for k, p in worlds if paths.count(p) > 1))
    if len(set(keys)) != len(keys):
        raise ValueError("two worlds share the key %r; rename one of the files" %
                         next(k for k in keys if keys.count(k) > 1))
    episodes = []
    for (key, path), seed, strategy, alpha in itertools.product(
            worlds, seeds_for(runs, first_seed), _unique(strategies), _unique(alphas)):
        episodes.append(Episode(key, path, strategy, float(alpha), seed))
    return episodes


def _unique(values):
    seen, out = set(), []
    for value in values:
        if value not in seen:
            seen.add(value)
            out.append(value)
    return out
