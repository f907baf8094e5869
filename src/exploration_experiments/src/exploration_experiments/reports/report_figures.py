"""Matplotlib figures of the report: unexplored area on a log axis against time and distance, one
line per run and the median per strategy (thesis Figs 6.4/6.6, redrawn so that the 95-100 % band
that decides the comparison is visible), box plots of the time to a coverage level, time to
termination per world (Figs 6.37/6.40), and the α sweep."""
import os

import matplotlib
matplotlib.use("Agg")   # files only; no display on the experiment machine
import matplotlib.pyplot as plt   # noqa: E402
import numpy as np   # noqa: E402

from exploration_experiments.episodes import episode_results as results   # noqa: E402
from exploration_experiments.reports.strategy_comparison import label   # noqa: E402

CURVE_POINTS = 300
DPI = 90                 # figures are committed with the results: small files
UNEXPLORED_FLOOR = 0.05  # % : the log axis' floor (a run at 100 % explored is drawn there)


def unexplored_at(rows, x_key, grid):
    """Unexplored % (100 − explored) of one run on `grid`: the last row at or before each x; a run
    holds its final value after it ends (the map does not shrink) and starts fully unexplored."""
    x = np.maximum.accumulate(np.array([row[x_key] for row in rows], float))  # guard noisy distance logs
    y = 100.0 - np.array([row["explored_pct"] for row in rows], float)
    index = np.searchsorted(x, grid, side="right") - 1
    out = np.where(index >= 0, y[np.clip(index, 0, None)], 100.0)
    return np.clip(out, UNEXPLORED_FLOOR, 100.0)


def median_curve(series, x_key, x_max, points=CURVE_POINTS):
    """(grid, median unexplored % over runs) on a common x grid, or (grid, None) without runs."""
    grid = np.linspace(0.0, x_max, points)
    stack = [unexplored_at(rows, x_key, grid) for rows in series if rows]
    if not stack:
        return grid, None
    return grid, np.median(np.vstack(stack), axis=0)


def unexplored_curves(world, runs_by_strategy, x_key, path):
    """Unexplored % on a log axis against time or distance: a thin line per run, the median per
    strategy thick, a dot where a run ended by itself and a cross where it was cut (time limit,
    crash). runs_by_strategy: {strategy: [(timeseries rows, termination)]}."""
    ends = [rows[-1][x_key] for runs in runs_by_strategy.values() for rows, _ in runs if rows]
    x_max = max(ends, default=1.0) or 1.0
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for index, (strategy, runs) in enumerate(runs_by_strategy.items()):
        color = "C%d" % index
        shown = [(rows, term) for rows, term in runs if rows]
        for rows, term in shown:
            x = [row[x_key] for row in rows]
            y = np.clip([100.0 - row["explored_pct"] for row in rows], UNEXPLORED_FLOOR, 100.0)
            ax.plot(x, y, color=color, linewidth=0.6, alpha=0.45)
            cut = term in ("time_limit", "crashed")
            ax.plot([x[-1]], [y[-1]], marker="x" if cut else "o", markersize=7 if cut else 4, color=color,
                    markeredgewidth=1.5, linestyle="none")
        grid, median = median_curve([rows for rows, _ in shown], x_key, x_max)
        if median is not None:
            ax.plot(grid, median, color=color, linewidth=2.2, label="%s (n=%d)" % (label(strategy), len(shown)))
    ax.plot([], [], "ko", markersize=4, label="run ended")
    ax.plot([], [], "kx", markersize=7, label="run cut (time limit / crash)")
    ax.set_yscale("log")
    ax.set_ylim(UNEXPLORED_FLOOR * 0.8, 100)
    ax.set_xlim(0, x_max * 1.02)
    for level in (10, 5, 1):
        ax.axhline(level, color="0.6", linewidth=0.6, linestyle=":")
    ax.set_xlabel("time [s] (simulated)" if x_key == "sim_time_s" else "distance travelled [m]")
    ax.set_ylabel("unexplored area [% of free area]")
    ax.grid(True, which="major", alpha=0.3)
    ax.set_title("%s: unexplored area vs %s" % (world, "time" if x_key == "sim_time_s" else "distance"))
    ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def level_boxes(values, worlds, strategies, level, path):
    """Box plots of the time to `level` % per world and strategy. values: {(world, strategy):
    [(value, kind)]} with kind exact / censored / never; censored values are drawn as open
    triangles at their lower bound, and runs that never got there are counted under the axis."""
    fig, ax = plt.subplots(figsize=(max(6, 1.3 * len(worlds) + 2), 4.2))
    width = 0.8 / max(1, len(strategies))
    never_notes = []
    for index, strategy in enumerate(strategies):
        color = "C%d" % index
        for w, world in enumerate(worlds):
            items = values.get((world, strategy), [])
            pos = w + (index - (len(strategies) - 1) / 2) * width
            finite = [v for v, kind in items if kind != "never"]
            if finite:
                ax.boxplot([finite], positions=[pos], widths=width * 0.85, patch_artist=True, manage_ticks=False,
                           boxprops={"facecolor": color, "alpha": 0.5}, medianprops={"color": "k"},
                           flierprops={"markersize": 3})
            censored = [v for v, kind in items if kind == "censored"]
            if censored:
                ax.plot([pos] * len(censored), censored, marker="^", markerfacecolor="none", color=color,
                        linestyle="none", markersize=6)
            never = sum(kind == "never" for _, kind in items)
            if never:
                never_notes.append((pos, never, color))
        ax.plot([], [], "s", color=color, alpha=0.5, label=label(strategy))
    ax.plot([], [], "^", markerfacecolor="none", color="k", linestyle="none", label="cut before (lower bound)")
    for pos, never, color in never_notes:
        ax.annotate("%d×∞" % never, (pos, 0), xycoords=("data", "axes fraction"), xytext=(0, 3),
                    textcoords="offset points", ha="center", fontsize=7, color=color)
    ax.set_xticks(np.arange(len(worlds)))
    ax.set_xticklabels(worlds, rotation=30, ha="right")
    ax.set_xlim(-0.6, len(worlds) - 0.4)
    ax.set_ylabel("time to %g %% explored [s]" % level)
    ax.set_title("time to %g %% of the free area (n×∞: runs that ended below it)" % level, fontsize=10)
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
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
    fig.savefig(path, dpi=DPI)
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
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def load_series(out_dir, rows):
    """{episode_dir: timeseries rows} of every run (crashed ones too: they are drawn as cut)."""
    return {row["episode_dir"]: results.read_timeseries(os.path.join(out_dir, row["episode_dir"])) for row in rows}
