"""DIR/report.md and DIR/comparison.csv for whatever episodes DIR holds, readable on its own.

First the comparison at matched coverage (time and distance to fixed shares of the free area,
paired by seed, censored runs kept; doc/matched_coverage.md), the early stop scored against the
coverage it reached, stopping by hand (thesis §6.5.1) and goal failures under both definitions;
then the thesis's own chapter 6 forms (Tables 6.12-6.15 at termination, Figs 6.4/6.6/6.37, α
sweep), the oracle ratio and the diagnostics."""
import math
import os

from exploration_experiments.reports import coverage_levels
from exploration_experiments.reports import early_stop_score
from exploration_experiments.reports import goal_failures
from exploration_experiments.reports import layout_fallbacks
from exploration_experiments.reports import lockstep_integrity
from exploration_experiments.reports import layout_snapshots
from exploration_experiments.reports import manual_stop
from exploration_experiments.reports import paired_comparison
from exploration_experiments.reports import report_figures as figures
from exploration_experiments.reports import strategy_comparison as comparison
from exploration_experiments.episodes.episode_matrix import format_alpha

COMPARISON_FILE = "comparison.csv"
WORLD_TABLE_LEVELS = (90.0, 95.0, 99.0)   # per-world tables (all levels are in comparison.csv)
BOX_LEVELS = (95.0, 99.0)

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


def _ratio(value):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "—"
    return "∞" if math.isinf(value) else "%.2f" % value


def _ordered_strategies(strategies):
    return paired_comparison.ordered_strategies(strategies)


def reachable_areas(oracles):
    """{world: reachable free area [m²]} from the oracle records (the cells the explored % counts)."""
    areas = {}
    for world, oracle in (oracles or {}).items():
        resolution = (oracle.get("parameters") or {}).get("resolution_m")
        if oracle.get("target_cells") and resolution:
            areas[world] = float(oracle["target_cells"]) * float(resolution) ** 2
    return areas


def write_report(out_dir, rows, oracles=None, header_lines=None, levels=coverage_levels.DEFAULT_LEVELS,
                 areas=None):
    """Write DIR/comparison.csv, figures under DIR/figures and DIR/report.md; returns the report path.

    `rows` come from summary_table.collect(DIR, levels); `areas` ({world: reachable free m²}) turn
    the early stop's missed share into m² (default: from the oracles)."""
    oracles = oracles or {}
    areas = areas if areas is not None else reachable_areas(oracles)
    fig_dir = os.path.join(out_dir, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    cells = comparison.cell_stats(rows)
    gains = comparison.world_gains(cells)
    worlds = sorted({row["world"] for row in rows})
    strategies = _ordered_strategies({row["strategy"] for row in rows})
    alphas = sorted({float(row["alpha"]) for row in rows})
    series = figures.load_series(out_dir, rows)
    matched = paired_comparison.comparisons(rows, levels)
    paired_comparison.write_csv(matched, os.path.join(out_dir, COMPARISON_FILE))
    stops = early_stop_score.scores(rows, series, areas)
    out = ["# Exploration experiment report", ""]
    out += list(header_lines or [])
    out += lockstep_integrity.flagged_lines(rows)
    out += _flagged_fallbacks(rows)
    out += _how_to_read(levels)
    out += _outcomes(rows, cells, worlds, strategies, alphas)
    for alpha in alphas:
        at_alpha = [r for r in rows if float(r["alpha"]) == alpha]
        out += _time_to_levels(at_alpha, worlds, strategies, levels, alpha)
        out += _matched_pooled(matched, levels, alpha)
        out += _matched_per_world(matched, worlds, levels, alpha)
        out += _early_stop(stops, alpha, areas)
    out += _manual_stop(manual_stop.manual_stops(rows), strategies)
    out += _goal_failure_ratios(rows, worlds, strategies, alphas)
    out += _coverage_figures(out_dir, fig_dir, rows, series, worlds, strategies, alphas, levels)
    for alpha in alphas:
        out += _table_6_12(cells, gains, worlds, alpha)
        out += _significance(gains, worlds, alpha)
        out += _overall(cells, gains, alpha)
        out += _all_strategies(cells, worlds, strategies, alpha)
    out += _oracle(cells, worlds, strategies, alphas, oracles)
    out += _termination_bars(out_dir, fig_dir, worlds, strategies, alphas, cells)
    if len(alphas) > 1:
        out += _alpha_sweep(fig_dir, cells, worlds, strategies, alphas)
    out += _snapshots(out_dir, rows)
    out += _goal_failure_reasons(out_dir, rows, strategies)
    out += _layout_fallbacks(rows)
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
           "Times are simulated seconds, distances ground-truth metres. *Completed*: the run ended by itself "
           "(termination `no_frontiers` or `early_stop`); *time limit* and *crashed* runs were cut.", "",
           "| world | strategy | α | runs | completed | early stop | time limit | crashed | final explored % (mean) |",
           "|---|---|---|---|---|---|---|---|---|"]
    for world in worlds:
        for strategy in strategies:
            for alpha in alphas:
                cell = cells.get((world, strategy, alpha))
                if cell:
                    explored = comparison.mean_std([r["explored_pct"] for r in rows if r["world"] == world and
                                                    r["strategy"] == strategy and float(r["alpha"]) == alpha])[0]
                    out.append("| %s | %s | %s | %d | %d | %d | %d | %d | %s |" % (
                        world, comparison.label(strategy), format_alpha(alpha), cell.runs, cell.completed,
                        cell.early_stops, cell.time_limit, cell.crashed, _num(explored, "%.1f")))
    return out + [""]


def _table_6_12(cells, gains, worlds, alpha):
    out = ["## Table 6.12 form (α = %s)" % format_alpha(alpha), "",
           "The thesis's own comparison at termination, kept for reference: time and distance at each run's end, which comes at "
           "different coverage for different strategies (an early stop ends short), so it is not a comparison at "
           "equal work; the matched-coverage tables above are. Mean ± std over the completed and time-limited runs; "
           "≥ marks a mean that includes time-limited runs at the limit (a lower bound); crashed runs are counted "
           "in *Runs*, not averaged. Gains are relative to *without L* (positive = faster / shorter); the "
           "goal-failure-ratio gain is in percentage points.", "",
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
    if cell is None or not cell.by_seed:
        return ["—", "—", "—"]
    bound = "≥ " if cell.lower_bounds else ""
    return [bound + _pm(cell.mean["sim_time_s"], cell.std["sim_time_s"], "%.0f", " s"),
            bound + _pm(cell.mean["distance_m"], cell.std["distance_m"], "%.0f", " m"),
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
           "Average of the per-world means at termination; \"std\" is the average of the per-world run-to-run "
           "std, as in the thesis. The pooled test pairs every (world, seed) on time relative to *without L*; "
           "time-limited runs are in at the limit.", "",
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
           "Layout calls and fallbacks are means per averaged run; a fallback is a goal request scored "
           "with the *without L* gain because the layout service was unavailable, failed, timed out or tied "
           "no frontier (doc/thesis_choices.md item 3), so many fallbacks make *with L* closer to *without L*.", "",
           "| world | strategy | averaged/runs | time | distance | g.f.r. | layout calls | fallbacks | "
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
                out.append("| %s | %s | %d/%d | %s |" % (world, comparison.label(strategy), len(cell.by_seed),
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
                     if (world, strategy, a) in cells and cells[(world, strategy, a)].by_seed]
            ratios.append(" / ".join(_num(m / oracle["time_s"], "%.2f") for m in means) if means else "—")
        out.append("| %s | %d | %.1f | %.0f m | %.0f s | %s |" % (
            world, oracle["viewpoints"], oracle["seen_pct"], oracle["length_m"], oracle["time_s"],
            " | ".join(ratios)))
    return out + [""]


def _termination_bars(out_dir, fig_dir, worlds, strategies, alphas, cells):
    out = []
    for alpha in alphas:
        if not any(cell.by_seed for (w, s, a), cell in cells.items() if a == alpha):
            continue
        bars = figures.time_per_world(cells, worlds, strategies, alpha,
                                      os.path.join(fig_dir, "time_per_world_a%s.png" % format_alpha(alpha)))
        out += ["### Time to termination per world (Figs 6.37/6.40 form, α = %s)" % format_alpha(alpha), "",
                "Mean over the completed and time-limited runs (the latter at the limit). Runs end at different "
                "coverage, so these bars do not compare strategies; the matched-coverage tables do.", "",
                "![time per world](%s)" % os.path.relpath(bars, out_dir), ""]
    return out


def _alpha_sweep(fig_dir, cells, worlds, strategies, alphas):
    out = ["## α sweep", "", "Mean ± std time to termination against α (doc/thesis_choices.md item 1: u = α·d̃ + (1−α)·ĩ).", "",
           "| world | strategy | " + " | ".join("α=%s" % format_alpha(a) for a in alphas) + " |",
           "|---|---|" + "---|" * len(alphas)]
    for world in worlds:
        for strategy in strategies:
            values = []
            for alpha in alphas:
                cell = cells.get((world, strategy, alpha))
                values.append(_pm(cell.mean["sim_time_s"], cell.std["sim_time_s"], "%.0f", " s")
                              if cell and cell.by_seed else "—")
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


FLAGGED_LISTED = 10  # the list at the top stays short; the section lists every run


def _share_text(row):
    value = layout_fallbacks.share(row)
    if value is None:
        return "—"
    text = "%.1f %%" % (100 * value)
    return "**%s %s**" % (layout_fallbacks.MARKER, text) if layout_fallbacks.flagged(row) else text


def _flagged_fallbacks(rows):
    """The runs where more than 5 % of the layout calls fell back, at the top of the report."""
    with_calls = [r for r in rows if layout_fallbacks.share(r) is not None]
    flagged = [r for r in with_calls if layout_fallbacks.flagged(r)]
    if not flagged:
        return []
    out = ["**%s Layout fallbacks above %g %%** in %d of %d runs with layout calls: the layout was often not "
           "used in them, so they show less of its effect than their strategy's name says (section *Layout "
           "fallbacks*)." % (layout_fallbacks.MARKER, 100 * layout_fallbacks.FLAG_SHARE, len(flagged),
                             len(with_calls)), ""]
    for row in flagged[:FLAGGED_LISTED]:
        out.append("- %s `%s`: %s of %s layout calls (%.1f %%): %s" % (
            layout_fallbacks.MARKER, row["episode_dir"], row["fallbacks"], row["layout_calls"],
            100 * layout_fallbacks.share(row), layout_fallbacks.reasons_text(row.get("fallbacks_by_reason"))))
    if len(flagged) > FLAGGED_LISTED:
        out.append("- … and %d more" % (len(flagged) - FLAGGED_LISTED))
    return out + [""]


def _layout_fallbacks(rows):
    runs = [r for r in rows if layout_fallbacks.uses_layout(r)]
    if not runs:
        return []
    out = ["## Layout fallbacks", "",
           "Per run of a layout strategy: the share of its layout calls that fell back, the layout not used "
           "(the *without L* gain instead; for `nbv_es`, no early-stop decision), as summary.json `fallbacks` / "
           "`layout_calls`, and why (`fallbacks_by_reason`; *unknown* for summaries written before the "
           "reasons were recorded). %s marks a share above %g %%; runs without layout calls "
           "have no share." % (layout_fallbacks.MARKER, 100 * layout_fallbacks.FLAG_SHARE), "",
           "| run | strategy | layout calls | fallbacks | share | reasons |", "|---|---|---|---|---|---|"]
    for row in runs:
        out.append("| %s | %s | %s | %s | %s | %s |" % (
            row["episode_dir"], comparison.label(row["strategy"]), _num(row.get("layout_calls"), "%d"),
            _num(row.get("fallbacks"), "%d"), _share_text(row),
            layout_fallbacks.reasons_text(row.get("fallbacks_by_reason"))))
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


def _how_to_read(levels):
    names = ", ".join("%s %%" % coverage_levels.level_name(level) for level in levels)
    return ["## How to read this report", "",
            "Strategies are compared at **matched coverage**: the simulated time and the ground-truth distance each "
            "run needed to map %s of the reachable free area, paired by seed (same world, same simulator noise). "
            "Per pair the effect is the ratio *a / b* (< 1: *a* is faster). No run is dropped: a run cut by the "
            "time limit or a crash before a level enters at its end value, a lower bound (**cut**); a run that "
            "ended by itself below a level (exploration complete or early stop) never gets there and loses the "
            "pair (**never**, ∞). Each gain comes with the number of pairs, the median ratio and its 95 %% "
            "bootstrap interval over pairs, and the two-sided Wilcoxon signed-rank test on the log ratios (zeros "
            "kept, Pratt). With n pairs the smallest Wilcoxon p is 2/2ⁿ (0.25 for 3 pairs, 0.002 for 10). Every "
            "row is in `comparison.csv`; the method is `doc/matched_coverage.md` of the exploration_experiments package." % names,
            ""]


def _obs_text(observations):
    """Median of a cell's observations, with the counts of cut and never-reached runs."""
    if not observations:
        return "—"
    values = sorted(o.value for o in observations)
    median = values[len(values) // 2] if len(values) % 2 else 0.5 * (values[len(values) // 2 - 1] +
                                                                        values[len(values) // 2])
    text = "∞" if math.isinf(median) else "%.0f" % median
    cut = sum(o.kind == coverage_levels.CENSORED for o in observations)
    never = sum(o.kind == coverage_levels.NEVER for o in observations)
    notes = ([("%d cut" % cut)] if cut else []) + ([("%d never" % never)] if never else [])
    return text + (" (%s)" % ", ".join(notes) if notes else "")


def _time_to_levels(rows, worlds, strategies, levels, alpha):
    out = ["## Time to coverage (α = %s)" % format_alpha(alpha), "",
           "Median simulated time [s] over runs to reach each share of the free area; *cut*: runs stopped by the "
           "time limit or a crash before it (their end time enters the median as a lower bound); *never*: runs that "
           "ended below it (counted as ∞).", "",
           "| world | strategy | runs | " + " | ".join("%s %%" % coverage_levels.level_name(l) for l in levels) +
           " | end explored % (min–max) |", "|---|---|---|" + "---|" * (len(levels) + 1)]
    for world in worlds:
        for strategy in strategies:
            cell = [r for r in rows if r["world"] == world and r["strategy"] == strategy]
            if not cell:
                continue
            pcts = [float(r["explored_pct"]) for r in cell]
            out.append("| %s | %s | %d | %s | %.1f–%.1f |" % (
                world, comparison.label(strategy), len(cell),
                " | ".join(_obs_text([coverage_levels.observe(r, "time", l) for r in cell]) for l in levels),
                min(pcts), max(pcts)))
    return out + [""]


def _contrast_name(item):
    return "%s vs %s" % (comparison.label(item.strategy_a), comparison.label(item.strategy_b))


def _ci(item):
    return "%s [%s, %s]" % (_ratio(item.median_ratio), _ratio(item.ci_low), _ratio(item.ci_high))


def _matched_pooled(matched, levels, alpha):
    pooled = [m for m in matched if m.world == "all" and m.alpha == alpha]
    if not pooled:
        return []
    worlds_note = "pooled over every world's pairs"
    out = ["## Matched-coverage comparison, %s (α = %s)" % (worlds_note, format_alpha(alpha)), ""]
    for measure, unit in (("time", "time"), ("distance", "distance")):
        out += ["### Ratio of the %s to each level (a / b, < 1: a faster)" % unit, "",
                "| a vs b | level | pairs | a faster | median ratio [95 % CI] | mean ratio | Wilcoxon p | cut a / b "
                "| never a / b |", "|---|---|---|---|---|---|---|---|---|"]
        for item in pooled:
            if item.measure != measure:
                continue
            out.append("| %s | %s %% | %d | %d | %s | %s | %s | %d / %d | %d / %d |" % (
                _contrast_name(item), coverage_levels.level_name(item.level), item.pairs, item.a_faster, _ci(item),
                _ratio(item.mean_ratio), _p(item.p_value), item.censored_a, item.censored_b, item.never_a,
                item.never_b))
        out.append("")
    return out


def _matched_per_world(matched, worlds, levels, alpha):
    shown = [level for level in WORLD_TABLE_LEVELS if level in [float(l) for l in levels]]
    per_world = [m for m in matched if m.world != "all" and m.alpha == alpha and m.measure == "time"]
    if not per_world or not shown:
        return []
    contrasts = []
    for m in per_world:
        if (m.strategy_a, m.strategy_b) not in contrasts:
            contrasts.append((m.strategy_a, m.strategy_b))
    index = {(m.world, m.strategy_a, m.strategy_b, m.level): m for m in per_world}
    out = ["### Per world: time ratio to %s (α = %s)" % (", ".join("%g %%" % l for l in shown), format_alpha(alpha)),
           "", "Median ratio a / b over the world's pairs, the number of pairs where *a* was faster, and the "
           "Wilcoxon p; † marks a cell with a cut or never-reached side.", "",
           "| world | a vs b | pairs | " + " | ".join("%g %%" % l for l in shown) + " |",
           "|---|---|---|" + "---|" * len(shown)]
    for a, b in contrasts:
        for world in worlds:
            items = [index.get((world, a, b, level)) for level in shown]
            if not any(items):
                continue
            cells = []
            for item in items:
                if item is None:
                    cells.append("—")
                    continue
                flag = "†" if item.censored_a + item.censored_b + item.never_a + item.never_b else ""
                cells.append("%s%s (%d/%d, p %s)" % (_ratio(item.median_ratio), flag, item.a_faster, item.pairs,
                                                    _p(item.p_value)))
            pairs = next(item.pairs for item in items if item)
            out.append("| %s | %s vs %s | %d | %s |" % (world, comparison.label(a), comparison.label(b), pairs,
                                                         " | ".join(cells)))
    return out + [""]


def _early_stop(stops, alpha, areas):
    mine = [s for s in stops if s.alpha == alpha]
    out = ["## Early stop at matched coverage (α = %s)" % format_alpha(alpha), "",
           "Each ES run against the same-seed run of the compared strategy: **ratio** = the ES run's end time / the "
           "time the compared run first reached the coverage the ES run ended at (< 1: stopping saved time; a "
           "compared run that never got that far enters at its end: its whole exploration when it ended by itself "
           "(*ended below*), a lower bound when it was cut); **missed** = the free area left unexplored (100 − final explored %%%s). *ES rule* rows "
           "evaluate the rule along *with L* runs (the first goal request at which every partial room's external "
           "area was below the threshold, thesis Fig. 6.40), without stopping them; *own end* = that moment / the "
           "run's own end." % (", and in m² of the reachable free area" if areas else ""), ""]
    if not mine:
        return out + ["No ES run or ES record in these episodes.", ""]
    out += ["| stop | vs | world | pairs | fired | stopped first | median ratio [95 % CI] | Wilcoxon p | own end "
            "| explored at stop (mean) | missed mean / max | missed m² (mean) | compared cut / ended below |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for item in sorted(mine, key=lambda s: (s.strategy, s.baseline, s.world == "all", s.world)):
        out.append("| %s | %s | %s | %d | %d | %d | %s | %s | %s | %s | %s / %s | %s | %d / %d |" % (
            _stop_label(item.strategy),
            comparison.label(item.baseline), "**all**" if item.world == "all" else item.world, item.pairs,
            item.fired, item.stopped_first, "%s [%s, %s]" % (_ratio(item.median_ratio), _ratio(item.ci_low),
                                                              _ratio(item.ci_high)),
            _p(item.p_value), _ratio(item.median_own_end_ratio), _num(item.mean_stop_pct, "%.1f", " %"),
            _num(item.mean_missed_pct, "%.2f", " %"), _num(item.max_missed_pct, "%.2f", " %"),
            _num(item.mean_missed_m2, "%.1f"), item.baseline_censored, item.baseline_never))
    if not any(s.strategy.endswith("(ES rule)") for s in mine):
        out += ["", "*ES rule* along *with L* runs: not recorded in these episodes (summary.json "
                "`layout_early_stop_first` is written by the navigator since the key was added)."]
    return out + [""]


def _stop_label(name):
    base, _, rest = name.partition(" ")
    return comparison.label(base) + (" " + rest if rest else "")


def _manual_stop(items, strategies):
    if not items:
        return []
    out = ["## Stopping by hand at 90 % and 95 % (thesis §6.5.1)", "",
           "The time saved if each run had been stopped once it mapped the level: 1 − min(time to level, end) / "
           "reference, against the run's own end and against the end of the same-seed *without L* run; the thesis "
           "estimates ~50 % at 90 % and ~38 % at 95 %. *Not reached*: runs that ended below the level (no saving); "
           "*cut*: runs whose end is the time limit or a crash, so their saving is a lower bound.", "",
           "| strategy | α | level | runs | not reached | cut | saving vs own end (mean / median) | "
           "saving vs without L end (mean / median) |", "|---|---|---|---|---|---|---|---|"]
    order = {s: i for i, s in enumerate(strategies)}
    for item in sorted(items, key=lambda i: (i.alpha, order.get(i.strategy, 99), i.level)):
        out.append("| %s | %s | %g %% | %d | %d | %d | %s / %s | %s / %s |" % (
            comparison.label(item.strategy), format_alpha(item.alpha), item.level, item.runs, item.unreached,
            item.censored, _num(100 * item.mean_saving_own, "%.1f", " %"),
            _num(100 * item.median_saving_own, "%.1f", " %"),
            _num(100 * item.mean_saving_vs_nbv, "%.1f", " %") if item.vs_nbv_pairs else "—",
            _num(100 * item.median_saving_vs_nbv, "%.1f", " %") if item.vs_nbv_pairs else "—"))
    return out + [""]


def _goal_failure_ratios(rows, worlds, strategies, alphas):
    out = ["## Goal failures under both definitions", "",
           "*failed / selected* is thesis Eq. 6.1 (summary `goal_failure_ratio`); its denominator includes the goals "
           "preempted because their frontier vanished on the way (the *preempted* column). *failed / ended* counts "
           "only the goals that ran to an outcome (succeeded or failed; navigator timeouts are failures). Totals over "
           "the runs, and the mean of the per-run ratios.", "",
           "| world | strategy | α | runs | selected | preempted | succeeded | failed | failed / selected | "
           "failed / ended |", "|---|---|---|---|---|---|---|---|---|---|"]
    for alpha in alphas:
        for world in worlds:
            for strategy in strategies:
                cell = [r for r in rows if r["world"] == world and r["strategy"] == strategy and
                        float(r["alpha"]) == alpha]
                if not cell:
                    continue
                total = {key: sum(int(r.get(key) or 0) for r in cell)
                         for key in ("goals_selected", "goals_preempted", "goals_succeeded", "goals_failed")}
                per_run = comparison.mean_std([r["goal_failure_ratio"] for r in cell])[0]
                per_run_ended = comparison.mean_std([r["goal_failure_ratio_ended"] for r in cell])[0]
                out.append("| %s | %s | %s | %d | %d | %d | %d | %d | %s | %s |" % (
                    world, comparison.label(strategy), format_alpha(alpha), len(cell), total["goals_selected"],
                    total["goals_preempted"], total["goals_succeeded"], total["goals_failed"],
                    _num(100 * per_run, "%.1f", " %"), _num(100 * per_run_ended, "%.1f", " %")))
    return out + [""]


def _coverage_figures(out_dir, fig_dir, rows, series, worlds, strategies, alphas, levels):
    out = ["## Unexplored area against time and distance", "",
           "Unexplored share of the free area on a log axis, so that the 95–100 %% band is visible: a thin line per "
           "run, the median over runs thick (a run holds its final value after it ends), a dot where a run ended by "
           "itself and a cross where it was cut. Then the time to %s per world and strategy as box plots." %
           " and ".join("%g %%" % l for l in BOX_LEVELS), ""]
    for alpha in alphas:
        at_alpha = [r for r in rows if float(r["alpha"]) == alpha]
        for world in worlds:
            runs = {}
            for strategy in strategies:
                mine = [r for r in at_alpha if r["world"] == world and r["strategy"] == strategy]
                if mine:
                    runs[strategy] = [(series.get(r["episode_dir"], []), r["termination"]) for r in mine]
            if not runs:
                continue
            tag = "%s_a%s" % (world, format_alpha(alpha))
            # File names kept from the explored-area plots they replace (users' scripts link them).
            t = figures.unexplored_curves(world, runs, "sim_time_s", os.path.join(fig_dir, tag + "_explored_vs_time.png"))
            d = figures.unexplored_curves(world, runs, "distance_m",
                                          os.path.join(fig_dir, tag + "_explored_vs_distance.png"))
            out += ["### %s (α = %s)" % (world, format_alpha(alpha)), "",
                    "![%s unexplored vs time](%s) ![%s unexplored vs distance](%s)" % (
                        world, os.path.relpath(t, out_dir), world, os.path.relpath(d, out_dir)), ""]
        for level in BOX_LEVELS:
            if level not in [float(l) for l in levels]:
                continue
            values = {}
            for r in at_alpha:
                o = coverage_levels.observe(r, "time", level)
                values.setdefault((r["world"], r["strategy"]), []).append((o.value, o.kind))
            path = figures.level_boxes(values, worlds, strategies, level, os.path.join(
                fig_dir, "time_to_%s_a%s.png" % (coverage_levels.level_name(level), format_alpha(alpha))))
            out += ["![time to %g %%](%s)" % (level, os.path.relpath(path, out_dir)), ""]
    return out
