"""DIR/report.md: the thesis's chapter 6 evaluation (Tables 6.12-6.15, Figs 6.4/6.6/6.37, α sweep,
oracle ratio) for whatever episodes DIR holds, readable on its own."""
import math
import os

from partial_map import goal_failures
from partial_map import layout_snapshots
from partial_map import report_figures as figures
from partial_map import strategy_comparison as comparison
from partial_map.episode_matrix import format_alpha

THESIS = {"with_l_gain": 10.1, "es_gain": 12.8, "with_l_gfr": 13.7, "without_l_gfr": 34.5}


def _num(value, fmt="%.0f", suffix=""):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "—"
    return (fmt % value) + suffix


def _pm(mean, std, fmt="%.0f", suffix=""):
    if mean is None or not math.isfinite(mean):
        return "—"
    spread = "" if std is None or not math.isfinite(std) else " ± " + _num(std, fmt)
    return _num(mean, fmt) + spread + suffix


def _p(value):
    return "—" if value is None or not math.isfinite(value) else ("%.3f" % value if value >= 0.001 else "<0.001")


def _ordered_strategies(strategies):
    known = ["nbv", "layout", "layout_es", "nearest"]
    return [s for s in known if s in strategies] + sorted(s for s in strategies if s not in known)


def write_report(out_dir, rows, oracles=None, header_lines=None):
    """Write figures under DIR/figures and DIR/report.md; returns the report path."""
    oracles = oracles or {}
    fig_dir = os.path.join(out_dir, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    cells = comparison.cell_stats(rows)
    gains = comparison.world_gains(cells)
    worlds = sorted({row["world"] for row in rows})
    strategies = _ordered_strategies({row["strategy"] for row in rows})
    alphas = sorted({float(row["alpha"]) for row in rows})
    series = figures.load_series(out_dir, rows)
    out = ["# Exploration experiment report", ""]
    out += list(header_lines or [])
    out += _outcomes(rows, cells, worlds, strategies, alphas)
    for alpha in alphas:
        out += _table_6_12(cells, gains, worlds, alpha)
        out += _significance(gains, worlds, alpha)
        out += _overall(cells, gains, alpha)
        out += _all_strategies(cells, worlds, strategies, alpha)
    out += _oracle(cells, worlds, strategies, alphas, oracles)
    out += _curves(out_dir, fig_dir, series, worlds, strategies, alphas, oracles, cells)
    if len(alphas) > 1:
        out += _alpha_sweep(fig_dir, cells, worlds, strategies, alphas)
    out += _snapshots(out_dir, rows)
    out += _goal_failure_reasons(out_dir, rows, strategies)
    out += _localization(rows, worlds, strategies)
    out += _failures(rows)
    path = os.path.join(out_dir, "report.md")
    with open(path, "w") as handle:
        handle.write("\n".join(out) + "\n")
    return path


def _outcomes(rows, cells, worlds, strategies, alphas):
    seeds = sorted({int(row["seed"]) for row in rows})
    out = ["## Runs", "",
           "%d episodes: %d worlds × %d strategies × %d α values; seeds %s (the same seeds for every strategy, "
           "so runs pair by seed)." % (len(rows), len(worlds), len(strategies), len(alphas),
                                      ", ".join(map(str, seeds))),
           "Times and distances are at termination (exploration complete, early stop or time limit), in "
           "simulated seconds and ground-truth metres, averaged over the *completed* runs (termination "
           "`no_frontiers` or `early_stop`); time-limited and crashed runs are counted, not averaged.", "",
           "| world | strategy | α | runs | completed | early stop | time limit | crashed | explored % (completed) |",
           "|---|---|---|---|---|---|---|---|---|"]
    for world in worlds:
        for strategy in strategies:
            for alpha in alphas:
                cell = cells.get((world, strategy, alpha))
                if cell:
                    out.append("| %s | %s | %s | %d | %d | %d | %d | %d | %s |" % (
                        world, comparison.label(strategy), format_alpha(alpha), cell.runs, cell.completed,
                        cell.early_stops, cell.time_limit, cell.crashed, _num(cell.explored_pct_mean, "%.1f")))
    return out + [""]


def _table_6_12(cells, gains, worlds, alpha):
    out = ["## Table 6.12 form (α = %s)" % format_alpha(alpha), "",
           "Mean ± std over completed runs. Gains are relative to *without L* (positive = faster / shorter); "
           "the goal-failure-ratio gain is in percentage points.", "",
           "| world | without L time | dist. | g.f.r. | with L time | dist. | g.f.r. | gain time | gain dist. "
           "| with L + ES time | dist. | g.f.r. | gain time | gain dist. |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for world in worlds:
        base = cells.get((world, "nbv", alpha))
        parts = [world]
        parts += _cell_cols(base)
        for strategy in ("layout", "layout_es"):
            parts += _cell_cols(cells.get((world, strategy, alpha)))
            g = gains.get((world, alpha, strategy))
            parts += [_num(g["sim_time_s"].gain_pct, "%.1f", "%") if g else "—",
                      _num(g["distance_m"].gain_pct, "%.1f", "%") if g else "—"]
        out.append("| " + " | ".join(parts) + " |")
    return out + [""]


def _cell_cols(cell):
    if cell is None or not cell.completed:
        return ["—", "—", "—"]
    return [_pm(cell.mean["sim_time_s"], cell.std["sim_time_s"], "%.0f", " s"),
            _pm(cell.mean["distance_m"], cell.std["distance_m"], "%.0f", " m"),
            _pm(100 * cell.mean["goal_failure_ratio"], 100 * cell.std["goal_failure_ratio"], "%.1f", "%")]


def _significance(gains, worlds, alpha):
    out = ["### Significance of each gain (α = %s)" % format_alpha(alpha), "",
           "Wilcoxon signed-rank test on runs paired by seed (two-sided) and Welch's t-test on the two "
           "samples. With n pairs the smallest possible Wilcoxon p is 2/2^n (0.25 for n = 3, 0.002 for "
           "n = 10): few runs cannot show significance.", "",
           "| world | strategy | metric | gain | pairs | Wilcoxon p | Welch p |", "|---|---|---|---|---|---|---|"]
    names = {"sim_time_s": "time", "distance_m": "distance", "goal_failure_ratio": "goal failure ratio"}
    for world in worlds:
        for strategy in ("layout", "layout_es"):
            g = gains.get((world, alpha, strategy))
            if not g:
                continue
            for metric, item in g.items():
                unit = " pp" if metric == "goal_failure_ratio" else "%"
                out.append("| %s | %s | %s | %s | %d | %s | %s |" % (
                    world, comparison.label(strategy), names[metric], _num(item.gain_pct, "%.1f", unit),
                    item.pairs, _p(item.wilcoxon_p), _p(item.welch_p)))
    return out + [""]


def _overall(cells, gains, alpha):
    out = ["### Averages over worlds (Tables 6.13-6.15 form, α = %s)" % format_alpha(alpha), "",
           "Average of the per-world means; \"std\" is the average of the per-world run-to-run std, as in the "
           "thesis. The pooled test pairs every (world, seed) on time relative to *without L*.", "",
           "| strategy | worlds | time | without L time | time gain | distance gain | g.f.r. | without L g.f.r. "
           "| pairs | pooled Wilcoxon p | thesis |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    thesis = {"layout": "%.1f %% gain, g.f.r. %.1f %% vs %.1f %%" % (THESIS["with_l_gain"], THESIS["with_l_gfr"],
                                                                  THESIS["without_l_gfr"]),
              "layout_es": "%.1f %% gain" % THESIS["es_gain"]}
    for strategy in ("layout", "layout_es"):
        o = comparison.overall(cells, gains, strategy, alpha)
        if o is None:
            continue
        out.append("| %s | %d | %s | %s | %s | %s | %s | %s | %d | %s | %s |" % (
            comparison.label(strategy), o.worlds, _pm(o.mean_time, o.mean_time_std, "%.0f", " s"),
            _pm(o.base_mean_time, o.base_mean_time_std, "%.0f", " s"), _num(o.mean_gain_pct, "%.1f", "%"),
            _num(o.mean_distance_gain_pct, "%.1f", "%"),
            _pm(100 * o.mean_gfr, 100 * o.mean_gfr_std, "%.1f", "%"),
            _pm(100 * o.base_mean_gfr, 100 * o.base_mean_gfr_std, "%.1f", "%"), o.pairs, _p(o.wilcoxon_p),
            thesis[strategy]))
    return out + [""]


def _all_strategies(cells, worlds, strategies, alpha):
    out = ["### Every strategy (α = %s)" % format_alpha(alpha), "",
           "Layout calls and fallbacks are means per completed run; a fallback is a goal request scored "
           "with the *without L* gain because the layout service was unavailable, failed, timed out or tied "
           "no frontier (SPEC §4 item 3), so many fallbacks make *with L* closer to *without L*.", "",
           "| world | strategy | completed/runs | time | distance | g.f.r. | layout calls | fallbacks | "
           "layout latency p50 / p95 [ms] |", "|---|---|---|---|---|---|---|---|---|"]
    for world in worlds:
        for strategy in strategies:
            cell = cells.get((world, strategy, alpha))
            if cell:
                done = list(cell.by_seed.values())
                extra = [_num(comparison.mean_std([r["layout_calls"] for r in done])[0], "%.1f"),
                         _num(comparison.mean_std([r["fallbacks"] for r in done])[0], "%.1f"),
                         "%s / %s" % (_num(comparison.mean_std([r["layout_latency_p50_ms"] for r in done])[0]),
                                      _num(comparison.mean_std([r["layout_latency_p95_ms"] for r in done])[0]))]
                out.append("| %s | %s | %d/%d | %s |" % (world, comparison.label(strategy), cell.completed,
                                                          cell.runs, " | ".join(_cell_cols(cell) + extra)))
    return out + [""]


def _oracle(cells, worlds, strategies, alphas, oracles):
    if not oracles:
        return []
    out = ["## Oracle bound", "",
           "With the full map known: a greedy set cover of viewpoints seeing every reachable free cell within "
           "laser range (360° ray casting), ordered by nearest neighbour + 2-opt, path lengths by shortest grid "
           "paths on the robot-inflated map; oracle time = length / maximum speed. The ratio is strategy mean "
           "time / oracle time (≥ 1; lower is better).", "",
           "| world | viewpoints | seen % of free | oracle length | oracle time | " +
           " | ".join("%s ratio" % comparison.label(s) for s in strategies) + " |",
           "|---|---|---|---|---|" + "---|" * len(strategies)]
    for world in worlds:
        oracle = oracles.get(world)
        if not oracle:
            continue
        ratios = []
        for strategy in strategies:
            means = [cells[(world, strategy, a)].mean["sim_time_s"] for a in alphas
                     if (world, strategy, a) in cells and cells[(world, strategy, a)].completed]
            ratios.append(" / ".join(_num(m / oracle["time_s"], "%.2f") for m in means) if means else "—")
        out.append("| %s | %d | %.1f | %.0f m | %.0f s | %s |" % (
            world, oracle["viewpoints"], oracle["seen_pct"], oracle["length_m"], oracle["time_s"],
            " | ".join(ratios)))
    return out + [""]


def _curves(out_dir, fig_dir, series, worlds, strategies, alphas, oracles, cells):
    out = ["## Explored area against time and distance (Figs 6.4/6.6 form)", "",
           "Mean over runs with a ±1 std band; a run keeps its final value after it ends. Dashed: the oracle.", ""]
    for alpha in alphas:
        for world in worlds:
            by_strategy = {s: series[(world, s, alpha)] for s in strategies if (world, s, alpha) in series}
            if not by_strategy:
                continue
            oracle = oracles.get(world) or {}
            tag = "%s_a%s" % (world, format_alpha(alpha))
            t = figures.explored_curves(world, by_strategy, "sim_time_s",
                                        os.path.join(fig_dir, tag + "_explored_vs_time.png"), oracle.get("time_s"))
            d = figures.explored_curves(world, by_strategy, "distance_m",
                                        os.path.join(fig_dir, tag + "_explored_vs_distance.png"),
                                        oracle.get("length_m"))
            out += ["### %s (α = %s)" % (world, format_alpha(alpha)), "",
                    "![%s explored vs time](%s) ![%s explored vs distance](%s)" % (
                        world, os.path.relpath(t, out_dir), world, os.path.relpath(d, out_dir)), ""]
        if not any(cell.completed for (w, s, a), cell in cells.items() if a == alpha):
            continue
        bars = figures.time_per_world(cells, worlds, strategies, alpha,
                                      os.path.join(fig_dir, "time_per_world_a%s.png" % format_alpha(alpha)))
        out += ["### Time to termination per world (Figs 6.37/6.40 form, α = %s)" % format_alpha(alpha), "",
                "![time per world](%s)" % os.path.relpath(bars, out_dir), ""]
    return out


def _alpha_sweep(fig_dir, cells, worlds, strategies, alphas):
    out = ["## α sweep", "", "Mean ± std time to termination against α (SPEC §4 item 1: u = α·d̃ + (1−α)·ĩ).", "",
           "| world | strategy | " + " | ".join("α=%s" % format_alpha(a) for a in alphas) + " |",
           "|---|---|" + "---|" * len(alphas)]
    for world in worlds:
        for strategy in strategies:
            values = []
            for alpha in alphas:
                cell = cells.get((world, strategy, alpha))
                values.append(_pm(cell.mean["sim_time_s"], cell.std["sim_time_s"], "%.0f", " s")
                              if cell and cell.completed else "—")
            out.append("| %s | %s | %s |" % (world, comparison.label(strategy), " | ".join(values)))
    out.append("")
    for world in worlds:
        path = figures.alpha_sweep(cells, world, strategies, alphas, os.path.join(fig_dir, world + "_alpha.png"))
        out += ["![%s α sweep](%s)" % (world, os.path.relpath(path, os.path.dirname(fig_dir))), ""]
    return out


def _snapshots(out_dir, rows):
    """Layout snapshots at 20/40/60/80/90/95 % explored (Figs 6.38/6.39), one episode per world."""
    out = []
    for world in sorted({row["world"] for row in rows}):
        row = layout_snapshots.pick_episode(rows, world, out_dir)
        if row is None:
            continue
        if not out:
            out = ["## Layout snapshots (Figs 6.38/6.39 form)", "",
                   "The map when the explored area first reached each level, with the layout the offline "
                   "analyzer reconstructs and predicts from it (`rosrun map_analyzer layout MAP`).", ""]
        out += ["### %s: %s, α = %s, seed %s" % (world, comparison.label(row["strategy"]),
                                                 format_alpha(float(row["alpha"])), row["seed"]), ""]
        cells, notes = [], []
        for pct, map_yaml in layout_snapshots.snapshot_maps(os.path.join(out_dir, row["episode_dir"])):
            image, error = layout_snapshots.render_layout(map_yaml)
            if image:
                cells.append("![%d %%](%s)" % (pct, os.path.relpath(image, out_dir)))
                notes.append("%d %%" % pct)
            else:
                notes.append("%d %%: %s" % (pct, error))
        out += [" ".join(cells), "", "Levels: " + "; ".join(notes) + ".", ""]
    return out


def _goal_failure_reasons(out_dir, rows, strategies):
    counts = goal_failures.count_by_strategy(out_dir, rows)
    if not counts:
        return []
    categories = sorted({c for counter in counts.values() for c in counter},
                        key=lambda c: -sum(counter[c] for counter in counts.values()))
    out = ["## Why goals failed", "",
           "Failed goals of all episodes by the planner's abort reason (goals.csv `reason`). *goal became a "
           "wall*: the goal cell turned occupied as the robot approached (the thesis's frontier that becomes "
           "a wall); *goal next to a wall*: it came within the robot radius of a newly seen wall.", "",
           "| reason | " + " | ".join(comparison.label(s) for s in strategies if s in counts) + " |",
           "|---|" + "---|" * sum(1 for s in strategies if s in counts)]
    for category in categories:
        out.append("| %s | %s |" % (category.replace("|", "/"), " | ".join(
            str(counts[s][category]) for s in strategies if s in counts)))
    return out + [""]


def _localization(rows, worlds, strategies):
    measured = [r for r in rows if r.get("slam_mean_error_m") is not None or
                r.get("map_aligned_within_1_cell") is not None]
    if not measured:
        return []
    out = ["## SLAM pose error and map alignment", "",
           "grid_slam's map -> base_link against the simulator's ground truth, sampled once per simulated "
           "second over each whole episode (summary.json `localization`), and the share of the final map's "
           "occupied cells within one map cell of a true wall (`map_alignment`), per world and strategy: "
           "means over runs, worst = the largest error of the runs.", "",
           "| world | strategy | runs | mean error [m] | max error [m] | walls within 1 cell |",
           "|---|---|---|---|---|---|"]

    def mean_of(cell, key, fmt):
        values = [float(r[key]) for r in cell if r.get(key) is not None]
        return fmt % (sum(values) / len(values)) if values else "—"

    for world in worlds:
        for strategy in strategies:
            cell = [r for r in measured if r["world"] == world and r["strategy"] == strategy]
            if cell:
                worst = [float(r["slam_max_error_m"]) for r in cell if r.get("slam_max_error_m") is not None]
                aligned = [100 * float(r["map_aligned_within_1_cell"]) for r in cell
                           if r.get("map_aligned_within_1_cell") is not None]
                out.append("| %s | %s | %d | %s | %s | %s |" % (
                    world, comparison.label(strategy), len(cell), mean_of(cell, "slam_mean_error_m", "%.3f"),
                    "%.3f" % max(worst) if worst else "—",
                    "%.1f %%" % (sum(aligned) / len(aligned)) if aligned else "—"))
    return out + [""]


def _failures(rows):
    bad = [row for row in rows if row["termination"] in ("crashed", "time_limit")]
    out = ["## Failures and time limits", ""]
    if not bad:
        return out + ["None: every episode ended by exploration complete or early stop.", ""]
    out += ["| episode | termination | explored % | reason | logs |", "|---|---|---|---|---|"]
    for row in bad:
        out.append("| %s | %s | %s | %s | %s |" % (
            row["episode_dir"], row["termination"], _num(row["explored_pct"], "%.1f"),
            (row.get("crash_reason") or "").replace("|", "/"), os.path.join(row["episode_dir"], "logs")))
    return out + [""]
