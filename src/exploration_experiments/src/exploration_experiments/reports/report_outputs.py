"""DIR/summary.csv, DIR/comparison.csv and DIR/report.md from the raw files of a results folder:
what `experiment` writes after a sweep and `report` regenerates from the episodes alone."""
import glob
import json
import os
import subprocess
import sys

from exploration_experiments.reports import coverage_levels
from exploration_experiments.reports import summary_table
from exploration_experiments.reports.experiment_report import write_report
from grid_tours.ground_truth_grid import load_ground_truth
from exploration_experiments.oracle.oracle_bound import cached_oracle
from exploration_experiments.episodes.wall_time_estimate import format_duration
from exploration_experiments.episodes.world_resolution import repository_root, resolve_world

INVOCATIONS_FILE = "invocations.jsonl"


def git_revision(root=None):
    """`git describe --always --dirty` of the workspace, or 'unknown'."""
    try:
        return subprocess.run(["git", "-C", root or repository_root(), "describe", "--always", "--dirty"],
                              capture_output=True, text=True, timeout=10).stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def read_invocations(out_dir):
    try:
        with open(os.path.join(out_dir, INVOCATIONS_FILE)) as handle:
            return [json.loads(line) for line in handle if line.strip()]
    except (OSError, ValueError):
        return []


def sweep_history(out_dir):
    """Report lines for every finished sweep in DIR: command, revision, episodes run, time."""
    lines = []
    for record in read_invocations(out_dir):
        if "actual_wall_s" in record and record.get("to_run"):
            revision = " at revision %s" % record["revision"] if record.get("revision") else ""
            lines.append("- %s UTC: `%s`%s: %d episodes in %s (estimated %s)" % (
                record["utc"], record["command"], revision, record["to_run"],
                format_duration(record["actual_wall_s"]), format_duration(record["estimated_wall_s"])))
    return lines


def episode_revisions(out_dir):
    """Revisions that ran this folder's episodes: from invocations.jsonl, else the 'Workspace
    revision' line of the report a sweep wrote before revisions were logged there."""
    found = [r["revision"] for r in read_invocations(out_dir) if r.get("revision") and r.get("to_run")]
    if found:
        return sorted(set(found), key=found.index)
    try:
        with open(os.path.join(out_dir, "report.md")) as handle:
            for line in handle:
                for marker in ("Workspace revision ", "Episodes ran at revision "):
                    if line.startswith(marker):
                        return [line[len(marker):].split(";")[0].split(" ")[0].strip().rstrip(".")]
    except OSError:
        pass
    return []


def oracles_for(out_dir, worlds, start=None, warn=sys.stderr):
    """{world key: oracle} for the worlds with episodes in DIR. `worlds` is [(key, path)]; a world
    whose file is unknown uses its cached DIR/oracle/<key>-*.json when there is exactly one."""
    oracles = {}
    cache = os.path.join(out_dir, "oracle")
    for key, path in worlds:
        if path:
            try:
                oracles[key] = cached_oracle(path, load_ground_truth(path), cache, start)
                continue
            except (ValueError, OSError, RuntimeError) as error:
                print("warning: no oracle for %s: %s" % (key, error), file=warn)
        cached = glob.glob(os.path.join(cache, "%s-*.json" % glob.escape(key)))
        if len(cached) == 1:
            try:
                with open(cached[0]) as handle:
                    oracles[key] = json.load(handle)
            except (OSError, ValueError):
                pass
    return oracles


def world_paths(keys):
    """[(key, path or None)] for world keys of summary rows: bundled names resolve; others not."""
    out = []
    for key in keys:
        try:
            out.append(resolve_world(key))
        except ValueError:
            out.append((key, None))
    return out


def build_outputs(out_dir, worlds, start, header_lines, levels=coverage_levels.DEFAULT_LEVELS):
    """Write summary.csv, comparison.csv and report.md (with figures) from everything DIR holds.

    `worlds` is [(key, path or None)]; only those with episodes get an oracle (an interrupted
    sweep's later worlds would only delay the report). Returns (report path, rows)."""
    rows = summary_table.collect(out_dir, levels)
    summary_table.write_csv(rows, os.path.join(out_dir, "summary.csv"), levels)
    with_episodes = {row["world"] for row in rows}
    oracles = oracles_for(out_dir, [(k, p) for k, p in worlds if k in with_episodes], start)
    return write_report(out_dir, rows, oracles, header_lines, levels), rows
