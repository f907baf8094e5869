"""`rosrun exploration_experiments experiment` (alias `rosrun partial_map experiment`): the command line of
doc/interfaces.md (thesis chapter 6 as one command).

    experiment --worlds W[,W...] --strategies S[,S...] [--alpha A[,A...]] [--runs N] [--seed S0]
               [--jobs J | --cluster local:N | --scheduler tcp://HOST:PORT] [--time-limit SECONDS]
               [--start X,Y,YAW] [--levels L[,L...]] --out DIR
"""
import argparse
import contextlib
import json
import os
import shlex
import signal
import sys
import time
from datetime import datetime, timezone

from exploration_experiments.reports import coverage_levels
from exploration_experiments.episodes import episode_results as results
from exploration_experiments.reports import summary_table
from exploration_experiments.episodes.dask_backend import BackendError, DaskBackend, parse_cluster, parse_scheduler
from exploration_experiments.episodes.episode_matrix import build_matrix
from exploration_experiments.episodes.episode_runner import COMMAND_OVERRIDE_VARIABLE, RunnerConfig
from exploration_experiments.episodes.episode_scheduler import run_all, split_finished
from grid_tours.ground_truth_grid import load_ground_truth
from exploration_experiments.reports.report_outputs import build_outputs, episode_revisions, git_revision, sweep_history
from exploration_experiments.episodes.process_cleanup import end_leftovers_under
from exploration_experiments.episodes.results_lock import FolderBusy, ResultsLock
from exploration_experiments.episodes.wall_time_estimate import estimate, format_duration
from exploration_experiments.episodes.world_resolution import repository_root, resolve_worlds

DEFAULT_STRATEGIES = "nbv,layout,layout_es"
# The exploration node's strategies (strategy_factory.cpp strategyNames(); a pytest keeps the two equal), so a
# misspelt name is refused before any episode starts instead of crashing every episode.
KNOWN_STRATEGIES = ("nearest", "nbv", "nbv_exp", "layout", "layout_es", "nbv_es", "layout_gain", "layout_room_first")


def _floats(text, what):
    try:
        return [float(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError("%s: comma-separated numbers expected, got %r" % (what, text))


def _alphas(text):
    values = _floats(text, "--alpha")
    if not values or any(not 0.0 <= v <= 1.0 for v in values):
        raise argparse.ArgumentTypeError("--alpha values must lie in [0, 1], got %r" % text)
    return values


def _start(text):
    values = _floats(text, "--start")
    if len(values) != 3:
        raise argparse.ArgumentTypeError("--start needs X,Y,YAW (metres, metres, radians), got %r" % text)
    return values


RESERVED_LAUNCH_ARGS = ("world", "strategy", "alpha", "seed", "results_dir", "time_limit", "sync", "start")


def _launch_arg(text):
    name, sep, value = text.partition(":=")
    if not sep or not name or not value or any(c.isspace() for c in name):
        raise argparse.ArgumentTypeError("--launch-arg needs NAME:=VALUE, got %r" % text)
    if name in RESERVED_LAUNCH_ARGS:
        raise argparse.ArgumentTypeError("%s is set by the runner itself (use its own option)" % name)
    return text


def _levels(text):
    try:
        return coverage_levels.parse_levels(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error))


def _positive_float(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("a number of seconds expected, got %r" % text)
    if not value > 0.0:
        raise argparse.ArgumentTypeError("must be positive, got %s" % text)
    return value


def _cluster(text):
    try:
        return parse_cluster(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error))


def _scheduler(text):
    try:
        return parse_scheduler(text)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error))


def _positive_int(text):
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError("must be at least 1, got %s" % text)
    return value


def parser():
    p = argparse.ArgumentParser(
        prog="experiment", description="Run an exploration experiment matrix (thesis chapter 6): every "
        "episode its own ROS graph, in parallel, resumable; writes DIR/summary.csv and DIR/report.md.")
    p.add_argument("--worlds", required=True, help="bundled names (worlds/<name>/<name>.world) or .world/.yaml paths")
    p.add_argument("--strategies", default=DEFAULT_STRATEGIES,
                   help="exploration strategies (nbv = without L, layout = with L, layout_es = with L + ES, nbv_es = without L + ES, "
                   "layout_gain = nbv gain + room area, layout_room_first = the robot's room first, "
                   "nearest ...); default %(default)s")
    p.add_argument("--alpha", type=_alphas, default=[0.5], help="criteria weight(s) α of Eq. 4.1; default 0.5")
    p.add_argument("--runs", type=_positive_int, default=10, help="runs per cell (seeds S0..S0+N-1); default 10")
    p.add_argument("--seed", type=int, default=0, help="first seed S0; default 0")
    p.add_argument("--jobs", type=_positive_int, default=1, help="episodes in parallel; default 1")
    dask = p.add_mutually_exclusive_group()
    dask.add_argument("--cluster", type=_cluster, default=None, metavar="local:N",
                      help="run the episodes on Dask: a local cluster of N single-threaded worker processes "
                           "on 127.0.0.1 (instead of --jobs)")
    dask.add_argument("--scheduler", type=_scheduler, default=None, metavar="tcp://HOST:PORT",
                      help="run the episodes on the running Dask cluster of this scheduler; its workers need "
                           "the workspace built at the same path (see doc/experiments.md)")
    p.add_argument("--time-limit", type=_positive_float, default=7200.0,
                   help="simulated seconds per episode before termination time_limit; default 7200")
    p.add_argument("--start", type=_start, default=None, help="robot start pose X,Y,YAW in the world frame "
                   "(default: the world file's robot pose)")
    p.add_argument("--launch-arg", type=_launch_arg, action="append", default=[], metavar="NAME:=VALUE",
                   help="extra argument for launch/explore.launch in every episode, e.g. goal_clearance:=0 "
                        "(repeatable); results are keyed without it, so use a separate --out per setting")
    p.add_argument("--levels", type=_levels, default=coverage_levels.DEFAULT_LEVELS,
                   help="coverage levels in percent of the free area for the matched-coverage comparison; default %s" %
                   ",".join(coverage_levels.level_name(l) for l in coverage_levels.DEFAULT_LEVELS))
    p.add_argument("--out", required=True, help="results folder (re-running with the same DIR resumes)")
    return p


def _free_areas(worlds):
    areas = {}
    for key, path in worlds:
        try:
            areas[key] = load_ground_truth(path).free_area_m2
        except (ValueError, OSError) as error:
            print("warning: cannot read the map of %s (%s); no oracle for it" % (key, error), file=sys.stderr)
    return areas


def report_header(out_dir, command_line, timing_line):
    revisions = episode_revisions(out_dir)
    header = ["Command: `%s`" % command_line, "",
              "Episodes ran at revision %s; report written at revision %s; %s; machine: %d CPU cores." % (
                  ", ".join(revisions) or "unknown", git_revision(), timing_line, os.cpu_count() or 0), ""]
    history = sweep_history(out_dir)
    if history:
        header += ["Sweeps that ran the episodes in this folder:", ""] + history + [""]
    return header


def main(argv=None):
    args = parser().parse_args(argv)
    command_line = "experiment " + " ".join(shlex.quote(a) for a in (sys.argv[1:] if argv is None else argv))
    try:
        worlds = resolve_worlds(args.worlds)
        strategies = [s.strip() for s in args.strategies.split(",") if s.strip()]
        unknown = [s for s in strategies if s not in KNOWN_STRATEGIES]
        # A substitute episode command (tests only) defines its own strategy names.
        if unknown and not os.environ.get(COMMAND_OVERRIDE_VARIABLE):
            raise ValueError("unknown strategy %s; known: %s" % (", ".join(map(repr, unknown)),
                                                                ", ".join(KNOWN_STRATEGIES)))
        episodes = build_matrix(worlds, strategies, args.alpha, args.runs, args.seed)
    except ValueError as error:
        print("experiment: %s" % error, file=sys.stderr)
        return 2
    launch_file = os.path.join(repository_root(), "launch", "explore.launch")
    if not os.environ.get(COMMAND_OVERRIDE_VARIABLE) and not os.path.isfile(launch_file):
        print("experiment: %s does not exist (is the workspace complete?)" % launch_file, file=sys.stderr)
        return 2
    out_dir = os.path.abspath(args.out)
    try:
        os.makedirs(out_dir, exist_ok=True)
        if not os.access(out_dir, os.W_OK | os.X_OK):
            raise PermissionError("not writable")
    except OSError as error:
        print("experiment: cannot write the results folder %s: %s" % (out_dir, error.strerror or error),
              file=sys.stderr)
        return 2
    try:
        with ResultsLock(out_dir):
            return _sweep(args, command_line, worlds, strategies, episodes, launch_file, out_dir)
    except FolderBusy as error:
        print("experiment: %s" % error, file=sys.stderr)
        return 2


def _sweep(args, command_line, worlds, strategies, episodes, launch_file, out_dir):
    start = ",".join("%g" % v for v in args.start) if args.start else None
    config = RunnerConfig(out_dir=out_dir, launch_file=launch_file, time_limit_s=args.time_limit, start=start,
                          snapshots=True, launch_args=tuple(args.launch_arg))
    # This sweep holds the folder's lock: any process of one of its episodes was left by an earlier
    # sweep killed with SIGKILL (the episodes run in sessions of their own). End them first.
    leftovers = end_leftovers_under(os.path.join(out_dir, "episodes"))
    if leftovers:
        print("ended %d processes left running by an earlier sweep of %s" % (len(leftovers), out_dir))
    done, pending = split_finished(episodes, out_dir)
    backend = _backend(args, pending)
    try:
        with backend or contextlib.nullcontext():
            return _run_sweep(args, command_line, worlds, strategies, episodes, config, out_dir, done, pending,
                              backend)
    except BackendError as error:
        print("experiment: %s" % error, file=sys.stderr)
        return 2


def _backend(args, pending):
    """The Dask backend when --cluster or --scheduler asks for it (started only when there is work), else
    None: the local pool of --jobs. distributed is imported only then."""
    if not pending or not (args.cluster or args.scheduler):
        return None
    if args.jobs != 1:
        print("note: --jobs is ignored with --cluster / --scheduler (the workers' threads run the episodes)",
              file=sys.stderr)
    return DaskBackend(local_workers=args.cluster, scheduler=args.scheduler)


def _run_sweep(args, command_line, worlds, strategies, episodes, config, out_dir, done, pending, backend):
    areas = _free_areas(worlds)
    finished = [results.read_summary(os.path.join(out_dir, row["episode_dir"]))
                for row in summary_table.collect(out_dir)]
    parallel = max(1, backend.threads()) if backend else args.jobs
    how = backend.text() if backend else "with %d jobs" % args.jobs
    guess = estimate(pending, [s for s in finished if s], areas, parallel, config.effective_wall_timeout())
    print("%d episodes (%d worlds x %d strategies x %d alpha x %d runs): %d finished before, %d to run %s"
          % (len(episodes), len(worlds), len(set(strategies)), len(args.alpha), args.runs, len(done),
             len(pending), how))
    print("estimated wall time: %s (%s)" % (format_duration(guess.total_s), guess.basis), flush=True)
    _log_invocation(out_dir, command_line, len(pending), guess.total_s, backend=_describe(args, backend))
    began = time.monotonic()
    interrupted = False
    not_run = []
    write_summary_csv = lambda *_: summary_table.write_csv(summary_table.collect(out_dir, args.levels),
                                                            os.path.join(out_dir, "summary.csv"), args.levels)
    # SIGTERM (kill, timeout, a job scheduler) ends the sweep as Ctrl-C does: running episodes stopped and
    # left for resume, report written. A background job of a shell ignores SIGINT, so this is its way out.
    previous = signal.signal(signal.SIGTERM, _raise_keyboard_interrupt)
    try:
        if backend:
            backend.run_all(pending, config, on_result=write_summary_csv,
                            on_failure=lambda episode, error: not_run.append(episode))
        else:
            run_all(pending, config, args.jobs, on_result=write_summary_csv)
    except KeyboardInterrupt:
        interrupted = True
        print("\ninterrupted: the running episodes were stopped and left unrecorded; run the same command "
              "again to resume", file=sys.stderr)
    finally:
        signal.signal(signal.SIGTERM, previous)
    actual = time.monotonic() - began
    timing = "sweep wall time %s for %d episodes %s (estimated %s)" % (
        format_duration(actual), len(pending), how, format_duration(guess.total_s))
    _log_invocation(out_dir, command_line, len(pending), guess.total_s, actual, backend=_describe(args, backend))
    report, rows = build_outputs(out_dir, worlds, args.start, report_header(out_dir, command_line, timing),
                                 args.levels)
    crashed = sum(1 for r in rows if r["termination"] == "crashed")
    print("actual wall time: %s (estimated %s)" % (format_duration(actual), format_duration(guess.total_s)))
    print("wrote %s and %s (%d episodes, %d crashed)" % (os.path.join(out_dir, "summary.csv"), report,
                                                         len(rows), crashed))
    if interrupted:
        return 130
    if not_run:
        print("experiment: %d episodes could not be run on the cluster (see above) and are left unrecorded; "
              "run the same command again to run them" % len(not_run), file=sys.stderr)
        return 1
    return 0


def _describe(args, backend):
    if backend:
        return backend.describe()
    if args.cluster or args.scheduler:   # asked for Dask, but nothing was left to run
        return {"kind": "dask", **({"cluster": "local:%d" % args.cluster} if args.cluster else
                                   {"scheduler": args.scheduler})}
    return {"kind": "local pool", "jobs": args.jobs}


def _raise_keyboard_interrupt(signum, _frame):
    raise KeyboardInterrupt("signal %d" % signum)


def _log_invocation(out_dir, command_line, pending, estimate_s, actual_s=None, backend=None):
    """One line when a sweep starts and one when it ends (with its actual wall time, the workspace
    revision that ran the episodes and the backend that ran them)."""
    record = {"utc": datetime.now(timezone.utc).isoformat(timespec="seconds"), "command": command_line,
              "to_run": pending, "estimated_wall_s": round(estimate_s, 1), "revision": git_revision()}
    if backend:
        record["backend"] = backend
    if actual_s is not None:
        record["actual_wall_s"] = round(actual_s, 1)
    with open(os.path.join(out_dir, "invocations.jsonl"), "a") as handle:
        handle.write(json.dumps(record) + "\n")
