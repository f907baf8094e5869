"""rosrun exploration_experiments compare_runs --a DIR[:STRATEGY[:ALPHA]] --b DIR[:STRATEGY[:ALPHA]]:
the matched-coverage comparison (doc/matched_coverage.md) of runs in two results folders, e.g. a
variant run with `--launch-arg distance_metric:=euclidean` into its own folder against the default.

Runs pair by (world, seed), per world and pooled; no run is dropped (paired_comparison). Each
folder's code revisions (its invocations.jsonl) are printed beside the table: a comparison across
revisions is only as good as the check that the revisions behave the same, which the reader must see.
"""
import argparse
import json
import math
import os
import sys

from exploration_experiments.reports import coverage_levels as levels_mod
from exploration_experiments.reports import paired_comparison as paired
from exploration_experiments.reports import summary_table

INVOCATIONS_FILE = "invocations.jsonl"


class SelectionError(ValueError):
    pass


def parse_selection(text):
    """'DIR[:STRATEGY[:ALPHA]]' -> (dir, strategy or None, alpha or None)."""
    parts = text.split(":")
    folder, strategy, alpha = parts[0], None, None
    if len(parts) > 3 or not folder:
        raise SelectionError("expected DIR[:STRATEGY[:ALPHA]], got %r" % text)
    if len(parts) >= 2 and parts[1]:
        strategy = parts[1]
    if len(parts) == 3 and parts[2]:
        try:
            alpha = float(parts[2])
        except ValueError:
            raise SelectionError("α must be a number in %r" % text)
    return folder, strategy, alpha


def select(rows, strategy, alpha):
    return [r for r in rows if (strategy is None or r["strategy"] == strategy)
            and (alpha is None or abs(float(r["alpha"]) - alpha) < 1e-9)]


def revisions(folder):
    """Code revisions that ran episodes in `folder`, in order of first use."""
    out = []
    try:
        with open(os.path.join(folder, INVOCATIONS_FILE)) as handle:
            for line in handle:
                try:
                    revision = json.loads(line).get("revision")
                except ValueError:
                    continue
                if revision and revision not in out:
                    out.append(revision)
    except OSError:
        pass
    return out


def load(text, levels):
    folder, strategy, alpha = parse_selection(text)
    if not os.path.isdir(os.path.join(folder, "episodes")):
        raise SelectionError("%s: not a results folder (no episodes/)" % folder)
    rows = select(summary_table.collect(folder, levels), strategy, alpha)
    if not rows:
        raise SelectionError("%s: no runs of strategy %s, α %s" % (folder, strategy or "any", alpha if alpha is not None else "any"))
    strategies = sorted({r["strategy"] for r in rows})
    alphas = sorted({float(r["alpha"]) for r in rows})
    if len(strategies) > 1 or len(alphas) > 1:
        raise SelectionError("%s holds %s at α %s: name one as DIR:STRATEGY:ALPHA" % (folder, ",".join(strategies), alphas))
    return rows, "%s (%s, α %g)" % (folder, strategies[0], alphas[0])


def compare_runs(rows_a, rows_b, levels, measures=levels_mod.MEASURES):
    """Comparison rows per world and pooled ("all"), for each measure and level."""
    worlds = sorted({r["world"] for r in rows_a} & {r["world"] for r in rows_b})
    return paired.per_world_and_pooled(rows_a, rows_b, worlds, levels, measures, rows_a[0]["strategy"],
                                       rows_b[0]["strategy"])


def _ratio(value):
    return "∞" if math.isinf(value) else "%.2f" % value


def markdown(items):
    lines = ["| world | measure | level | pairs | median a/b [95 % CI] | a faster | cut a/b | never a/b | Wilcoxon p |",
             "|---|---|---|---|---|---|---|---|---|"]
    for c in items:
        lines.append("| %s | %s | %s %% | %d | %s [%s, %s] | %d | %d/%d | %d/%d | %.3g |" % (
            c.world, c.measure, levels_mod.level_name(c.level), c.pairs, _ratio(c.median_ratio), _ratio(c.ci_low),
            _ratio(c.ci_high), c.a_faster, c.censored_a, c.censored_b, c.never_a, c.never_b, c.p_value))
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--a", required=True, help="DIR[:STRATEGY[:ALPHA]]: the runs whose ratio a/b < 1 means faster")
    ap.add_argument("--b", required=True, help="DIR[:STRATEGY[:ALPHA]]: the reference runs")
    ap.add_argument("--levels", default="90,95,99", help="coverage levels in %% of the free area; default 90,95,99")
    ap.add_argument("--pooled-only", action="store_true", help="print the pooled rows only")
    ap.add_argument("--csv", help="also write every row here")
    args = ap.parse_args(argv)
    try:
        levels = levels_mod.parse_levels(args.levels)
        rows_a, name_a = load(args.a, levels)
        rows_b, name_b = load(args.b, levels)
    except ValueError as error:
        print("compare_runs: %s" % error, file=sys.stderr)
        return 2
    items = compare_runs(rows_a, rows_b, levels)
    if not items:
        print("compare_runs: no (world, seed) is in both selections", file=sys.stderr)
        return 2
    folder_a, folder_b = parse_selection(args.a)[0], parse_selection(args.b)[0]
    rev_a, rev_b = revisions(folder_a), revisions(folder_b)
    print("a: %s, revisions %s" % (name_a, ", ".join(rev_a) or "unknown"))
    print("b: %s, revisions %s" % (name_b, ", ".join(rev_b) or "unknown"))
    if len(rev_a) > 1 or len(rev_b) > 1 or rev_a != rev_b:
        print("note: the runs come from more than one code revision")
    print()
    print(markdown([c for c in items if c.world == "all" or not args.pooled_only]))
    if args.csv:
        paired.write_csv(items, args.csv)
    return 0
