"""Matplotlib figures of the report: explored area against time and distance, mean ± std band
per strategy (thesis Figs 6.4/6.6), time per world (Figs 6.37/6.40), and the α sweep."""
import os

import matplotlib
matplotlib.use("Agg")   # files only; no display on the experiment machine
import matplotlib.pyplot as plt   # noqa: E402
import numpy as np   # noqa: E402

from partial_map import episode_results as results   # noqa: E402
from partial_map.strategy_comparison import label   # noqa: E402

CURVE_POINTS = 200


def mean_curve(series, x_key, x_max, points=CURVE_POINTS):
    """Mean and std of explored % over runs on a common x grid.

    A run holds its final value after it ends (the map does not shrink), and starts at 0.
    """
    grid = np.linspace(0.0, x_max, points)
    stack = []
    for rows in series:
        if not rows:
            continue
        x = np.array([row[x_key] for row in rows])
        y = np.array([row["explored_pct"] for row in rows])
        order = np.argsort(x, kind="stable")
        x, y = np.maximum.accumulate(x[order]), y[order]   # distance never decreases; guard noisy logs
        stack.append(np.interp(grid, x, y, left=0.0, right=y[-1]))
    if not stack:
        return grid, None, None
    stack = np.vstack(stack)
    return grid, stack.mean(axis=0), (stack.std(axis=0, ddof=1) if len(stack) > 1 else np.zeros(points))


def explored_curves(world, series_by_strategy, x_key, path, oracle_x=None):
    """One figure: explored % against `x_key` ('sim_time_s' or 'distance_m'), a band per strategy."""
    x_max = max((rows[-1][x_key] for runs in series_by_strategy.values() for rows in runs if rows), default=1.0)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for strategy, runs in series_by_strategy.items():
        grid, mean, std = mean_curve(runs, x_key, max(x_max, 1e-6))
        if mean is None:
            continue
        line, = ax.plot(grid, mean, label="%s (n=%d)" % (label(strategy), sum(1 for r in runs if r)))
        ax.fill_between(grid, np.clip(mean - std, 0, 100), np.clip(mean + std, 0, 100),
                        color=line.get_color(), alpha=0.2)
    if oracle_x:
        ax.axvline(oracle_x, color="k", linestyle="--", linewidth=1, label="oracle")
    ax.set_xlabel("time [s] (simulated)" if x_key == "sim_time_s" else "distance travelled [m]")
    ax.set_ylabel("explored area [%]")
    ax.set_ylim(0, 101)
    ax.set_xlim(0, x_max)
    ax.grid(True, alpha=0.3)
    ax.set_title("%s: explored area vs %s" % (world, "time" if x_key == "sim_time_s" else "distance"))
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def time_per_world(cells, worlds, strategies, alpha, path):
    """Grouped bars: mean time to termination per world and strategy, std as error bar (Figs 6.37/6.40)."""
    fig, ax = plt.subplots(figsize=(max(6, 1.2 * len(worlds) + 2), 4))
    width = 0.8 / max(1, len(strategies))
    positions = np.arange(len(worlds))
    for index, strategy in enumerate(strategies):
        means, stds = [], []
        for world in worlds:
            cell = cells.get((world, strategy, alpha))
            means.append(cell.mean["sim_time_s"] if cell else np.nan)
            stds.append(cell.std["sim_time_s"] if cell else np.nan)
        shown = [i for i, m in enumerate(means) if np.isfinite(m)]
        if not shown:
            continue
        ax.bar(positions[shown] + (index - (len(strategies) - 1) / 2) * width, [means[i] for i in shown], width,
               yerr=np.nan_to_num([stds[i] for i in shown]), capsize=3, label=label(strategy))
    ax.set_xticks(positions)
    ax.set_xticklabels(worlds, rotation=30, ha="right")
    ax.set_ylabel("time to termination [s]")
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def alpha_sweep(cells, world, strategies, alphas, path):
    """Mean ± std time against α, one line per strategy."""
    fig, ax = plt.subplots(figsize=(6, 4))
    for strategy in strategies:
        points = [(a, cells[(world, strategy, a)]) for a in alphas if (world, strategy, a) in cells]
        if not points:
            continue
        ax.errorbar([a for a, _ in points], [c.mean["sim_time_s"] for _, c in points],
                    yerr=np.nan_to_num([c.std["sim_time_s"] for _, c in points]), marker="o", capsize=3,
                    label=label(strategy))
    ax.set_xlabel("α (weight of the distance in the utility)")
    ax.set_ylabel("time to termination [s]")
    ax.set_title("%s: α sweep" % world)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def load_series(out_dir, rows):
    """{(world, strategy, alpha): [timeseries rows per run]} for runs that did not crash."""
    series = {}
    for row in rows:
        if row["termination"] == "crashed":
            continue
        key = (row["world"], row["strategy"], float(row["alpha"]))
        series.setdefault(key, []).append(results.read_timeseries(os.path.join(out_dir, row["episode_dir"])))
    return series
