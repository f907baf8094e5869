"""`rosrun exploration_experiments report DIR [--levels L[,L...]]`: summary.csv, comparison.csv and report.md
(with its figures) regenerated from a results folder's raw episode files alone (summary.json,
timeseries.csv, goals.csv), so that a change to the report never needs a re-run."""
import argparse
import os
import shlex
import sys

from exploration_experiments.reports import coverage_levels
from exploration_experiments.reports import summary_table
from exploration_experiments.episodes.experiment_cli import report_header
from exploration_experiments.reports.report_outputs import build_outputs, world_paths
from exploration_experiments.episodes.results_lock import FolderBusy, ResultsLock


def parser():
    p = argparse.ArgumentParser(prog="report", description="Regenerate DIR/summary.csv, DIR/comparison.csv and "
                                "DIR/report.md from the episodes under DIR/episodes (no episode is run).")
    p.add_argument("out", metavar="DIR", help="a results folder written by `rosrun exploration_experiments experiment`")
    p.add_argument("--levels", default=",".join(coverage_levels.level_name(l) for l in coverage_levels.DEFAULT_LEVELS),
                   help="coverage levels in percent of the free area; default %(default)s")
    return p


def main(argv=None):
    args = parser().parse_args(argv)
    try:
        levels = coverage_levels.parse_levels(args.levels)
    except ValueError as error:
        print("report: %s" % error, file=sys.stderr)
        return 2
    out_dir = os.path.abspath(args.out)
    if not os.path.isdir(os.path.join(out_dir, "episodes")):
        print("report: %s has no episodes/ folder (not a results folder of `experiment`)" % out_dir, file=sys.stderr)
        return 2
    command = "report " + " ".join(shlex.quote(a) for a in (sys.argv[1:] if argv is None else argv))
    try:
        with ResultsLock(out_dir):
            rows = summary_table.collect(out_dir, levels)
            if not rows:
                print("report: no readable summary.json under %s/episodes" % out_dir, file=sys.stderr)
                return 2
            worlds = world_paths(sorted({row["world"] for row in rows}))
            path, rows = build_outputs(out_dir, worlds, None, report_header(out_dir, command, "regenerated from "
                                                                            "the episode files"), levels)
    except FolderBusy as error:
        print("report: %s" % error, file=sys.stderr)
        return 2
    print("wrote %s, %s and %s (%d episodes)" % (os.path.join(out_dir, "summary.csv"),
                                                 os.path.join(out_dir, "comparison.csv"), path, len(rows)))
    return 0
