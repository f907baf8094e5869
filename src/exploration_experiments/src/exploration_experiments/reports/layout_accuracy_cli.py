"""rosrun exploration_experiments layout_accuracy SWEEP_DIR --out DIR [--worlds W,...] [--levels L,...]
[--strategies S,...] [--recompute]: map_analyzer's rooms on every map snapshot of a sweep's episodes against the
worlds' ground-truth rooms (map_analyzer's doc/measurements/2026-12-18-layout-accuracy.md).

A snapshot is `episodes/<world>/<strategy>/a<alpha>/s<seed>/snapshots/map_<L>.yaml` (map_snapshots: the SLAM map
when L % was explored). Its layout is the sweep's `map_<L>_layout/rooms.geojson` when the report already made
one (read only; `--recompute` ignores them), else the offline CLI of doc/interfaces.md is run once
(`rosrun map_analyzer layout MAP --out DIR`) into DIR/layouts/, which later runs reuse; nothing is written into
SWEEP_DIR. Writes DIR/layout_accuracy.csv (one row per room of every layout), DIR/layout_accuracy.md (the
tables) and DIR/layout_accuracy.png (area ratio and IoU against explored %). A world without its
`<world>_rooms.json`, a missing or unreadable map and a failing layout CLI are one line each on stderr and in the
.md; the rest goes on.
"""
import argparse
import csv
import glob
import os
import re
import subprocess
import sys

from . import layout_accuracy as accuracy
from . import layout_accuracy_tables as tables

LAYOUT_COMMAND = ["rosrun", "map_analyzer", "layout"]
LAYOUT_TIMEOUT_S = 300
KEY_COLUMNS = ["world", "strategy", "alpha", "seed", "level", "layout_source"]
COLUMNS = KEY_COLUMNS + accuracy.SCORE_COLUMNS
SNAPSHOT = re.compile(r"episodes/([^/]+)/([^/]+)/a([^/]+)/s(\d+)/snapshots/map_(\d+)\.yaml$")


def find_snapshots(sweep_dir, worlds=None, strategies=None, levels=None):
    """[(world, strategy, alpha, seed, level, yaml path)] sorted; the filters are sets or None."""
    out = []
    pattern = os.path.join(sweep_dir, "episodes", "*", "*", "a*", "s*", "snapshots", "map_*.yaml")
    for path in glob.glob(pattern):
        match = SNAPSHOT.search(path.replace(os.sep, "/"))
        if not match:
            continue
        world, strategy, alpha, seed, level = match.groups()
        if (worlds and world not in worlds) or (strategies and strategy not in strategies) or \
                (levels and int(level) not in levels):
            continue
        out.append((world, strategy, alpha, int(seed), int(level), path))
    return sorted(out, key=lambda s: (s[0], s[1], s[2], s[3], s[4]))


def world_ground_truth(world, root=None):
    """(start pose (x, y, yaw) in the world frame, TrueRoom list in the map frame) of a bundled world;
    LayoutAccuracyError with a one-line reason."""
    from map_formats.stage_world import WorldFormatError, load_stage_world
    from ..episodes.world_resolution import resolve_world
    try:
        _, path = resolve_world(world, root)
    except ValueError as error:
        raise accuracy.LayoutAccuracyError(str(error))
    if not path.endswith(".world"):
        raise accuracy.LayoutAccuracyError("world %s: %s has no start pose (a .world is needed)" % (world, path))
    try:
        start = load_stage_world(path).robot_pose
    except WorldFormatError as error:
        raise accuracy.LayoutAccuracyError(str(error))
    if start is None:
        raise accuracy.LayoutAccuracyError("world %s: %s has no robot, so no start pose" % (world, path))
    rooms_json = os.path.join(os.path.dirname(path), world + "_rooms.json")
    return start, accuracy.load_true_rooms(rooms_json, start)


def load_grid(map_yaml):
    from map_formats import MapFormatError, map_server
    try:
        meta, occupancy = map_server.load(map_yaml)
    except (MapFormatError, OSError) as error:
        raise accuracy.LayoutAccuracyError(str(error))
    if abs(meta.origin[2]) > 1e-9:
        raise accuracy.LayoutAccuracyError("%s: a rotated map origin is not supported" % map_yaml)
    return accuracy.OccupancyGrid(occupancy, float(meta.resolution), (float(meta.origin[0]), float(meta.origin[1])))


def run_layout(map_yaml, out_dir, command=None):
    """(rooms.geojson path, None) or (None, one-line reason); runs the layout CLI only when out_dir has none."""
    geojson = os.path.join(out_dir, "rooms.geojson")
    if os.path.isfile(geojson):
        return geojson, None
    os.makedirs(out_dir, exist_ok=True)
    try:
        done = subprocess.run(list(command or LAYOUT_COMMAND) + [map_yaml, "--out", out_dir],
                              capture_output=True, text=True, timeout=LAYOUT_TIMEOUT_S)
    except (OSError, subprocess.TimeoutExpired) as error:
        return None, "layout CLI failed: %s" % str(error).splitlines()[0]
    if done.returncode != 0 or not os.path.isfile(geojson):
        reason = (done.stderr.strip().splitlines() or done.stdout.strip().splitlines() or ["no output"])[-1]
        return None, "layout CLI exit %d: %s" % (done.returncode, reason[:200])
    return geojson, None


def layout_for(snapshot, out_dir, recompute=False, command=None):
    """(geojson path, source 'sweep' | 'computed', None) or (None, None, reason) for one snapshot."""
    world, strategy, alpha, seed, level, map_yaml = snapshot
    sweep_layout = os.path.join(os.path.splitext(map_yaml)[0] + "_layout", "rooms.geojson")
    if not recompute and os.path.isfile(sweep_layout):
        return sweep_layout, "sweep", None
    cache = os.path.join(out_dir, "layouts", world, strategy, "a" + alpha, "s%d" % seed, "map_%d" % level)
    path, reason = run_layout(map_yaml, cache, command)
    return path, ("computed" if path else None), reason


def _cell(value):
    if value is None:
        return ""
    if isinstance(value, float):
        return "%.4g" % value if abs(value) < 1e4 else "%.1f" % value
    return value


def write_csv(path, rows):
    with open(path, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=COLUMNS, extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            writer.writerow({k: _cell(row.get(k)) for k in COLUMNS})


def read_csv(path):
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def score_sweep(sweep_dir, out_dir, worlds=None, strategies=None, levels=None, recompute=False, command=None,
                root=None, log=None):
    """(rows, problems): every room of every snapshot's layout, scored; one line per snapshot or world not scored."""
    log = log or (lambda line: None)
    snapshots = find_snapshots(sweep_dir, worlds, strategies, levels)
    truths, problems, rows = {}, [], []
    for k, snapshot in enumerate(snapshots):
        world, strategy, alpha, seed, level, map_yaml = snapshot
        name = "%s/%s/a%s/s%d map_%d" % (world, strategy, alpha, seed, level)
        if world not in truths:
            try:
                truths[world] = world_ground_truth(world, root)
            except accuracy.LayoutAccuracyError as error:
                truths[world] = None
                problems.append("%s: no ground truth: %s" % (world, error))
                log(problems[-1])
        if truths[world] is None:
            continue
        try:
            grid = load_grid(map_yaml)
        except accuracy.LayoutAccuracyError as error:
            problems.append("%s: %s" % (name, error))
            log(problems[-1])
            continue
        geojson, source, reason = layout_for(snapshot, out_dir, recompute, command)
        if geojson is None:
            problems.append("%s: %s" % (name, reason))
            log(problems[-1])
            continue
        try:
            layout = accuracy.load_layout_rooms(geojson)
        except accuracy.LayoutAccuracyError as error:
            problems.append("%s: %s" % (name, error))
            log(problems[-1])
            continue
        for row in accuracy.score_layout(layout, truths[world][1], grid):
            row.update({"world": world, "strategy": strategy, "alpha": alpha, "seed": seed, "level": level,
                        "layout_source": source})
            rows.append(row)
        if (k + 1) % 20 == 0 or k + 1 == len(snapshots):
            log("layout_accuracy: %d / %d snapshots" % (k + 1, len(snapshots)))
    return rows, problems


def _set(text, cast=str):
    return {cast(part.strip()) for part in text.split(",") if part.strip()} if text else None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep", help="a sweep folder (holding episodes/)")
    ap.add_argument("--out", required=True, help="output folder (layout_accuracy.csv / .md / .png, layouts/ cache)")
    ap.add_argument("--worlds", help="comma-separated world names (default: every world of the sweep)")
    ap.add_argument("--levels", help="comma-separated explored %% levels of the snapshots (default: all)")
    ap.add_argument("--strategies", help="comma-separated strategies (default: all)")
    ap.add_argument("--recompute", action="store_true",
                    help="run the layout CLI on every snapshot, not reading the sweep's own map_<L>_layout folders")
    args = ap.parse_args(argv)
    if not os.path.isdir(os.path.join(args.sweep, "episodes")):
        print("layout_accuracy: error: %s has no episodes/ folder" % args.sweep, file=sys.stderr)
        return 1
    out = os.path.abspath(args.out)
    if os.path.commonpath([out, os.path.abspath(args.sweep)]) == os.path.abspath(args.sweep):
        print("layout_accuracy: error: --out must be outside the sweep folder", file=sys.stderr)
        return 1
    try:
        levels = _set(args.levels, int)
    except ValueError:
        print("layout_accuracy: error: --levels takes integers, got %r" % args.levels, file=sys.stderr)
        return 1
    os.makedirs(out, exist_ok=True)
    rows, problems = score_sweep(args.sweep, out, _set(args.worlds), _set(args.strategies), levels,
                                 args.recompute, log=lambda line: print(line, file=sys.stderr, flush=True))
    write_csv(os.path.join(out, "layout_accuracy.csv"), rows)
    rows = read_csv(os.path.join(out, "layout_accuracy.csv"))   # the tables are made from what the CSV says
    command = "rosrun exploration_experiments layout_accuracy " + " ".join(sys.argv[1:] if argv is None else argv)
    header = ["Command: `%s`" % command, "", "Sweep: `%s`. Layouts: %d snapshots from the sweep's own map_<L>_layout "
              "folders, %d computed by `rosrun map_analyzer layout`." % (
                  os.path.abspath(args.sweep),
                  len({(r["world"], r["strategy"], r["seed"], r["level"]) for r in rows if r["layout_source"] == "sweep"}),
                  len({(r["world"], r["strategy"], r["seed"], r["level"]) for r in rows if r["layout_source"] == "computed"}))]
    with open(os.path.join(out, "layout_accuracy.md"), "w") as handle:
        handle.write(tables.markdown(rows, header, problems))
    if rows:
        tables.figure(rows, os.path.join(out, "layout_accuracy.png"))
    print("layout_accuracy: %d rooms scored, %d problems; wrote %s/layout_accuracy.{csv,md%s}"
          % (len(rows), len(problems), out, ",png" if rows else ""))
    return 0
