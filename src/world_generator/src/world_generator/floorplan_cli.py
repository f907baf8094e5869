"""``rosrun world_generator import_floorplan``: floor-plan images with a GT segmentation as worlds (doc/interfaces.md).

    import_floorplan MAP --gt GT [--resolution R] --out DIR [--name N]      -> DIR/<name>.world, ...
    import_floorplan --batch FOLDER [--out CACHE] [--resolution R] [--force] -> CACHE/<name>/<name>.world, ...,
                                                                               CACHE/index.csv

The batch form pairs ``<name>.png`` with ``<name>_gt_segmentation.png`` (the IPA test maps'
naming) and skips a plan whose outputs are all newer than both its images and were made at the
same resolution. Every error ends with one line on stderr and exit status 1; the rules are in
world_generator.floorplan_importer.
"""
import argparse
import csv
import glob
import json
import math
import os
import sys

from . import world_bundle
from .floorplan_importer import FloorplanError, import_floorplan
from .import_cli import _finish

PROG = "import_floorplan"
GT_SUFFIX = "_gt_segmentation"
INDEX_COLUMNS = ["name", "source_width_px", "source_height_px", "width_m", "height_m", "resolution",
                 "free_area_m2", "robot_reachable_area_m2", "start_x", "start_y", "start_yaw",
                 "gt_rooms", "gt_segments_dropped", "world"]


class UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        # main() prints it on one line with status 1, like every other refusal of this command.
        raise UsageError("%s (see --help)" % message)


def default_cache() -> str:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "explore_realmaps")


def parse_args(argv):
    ap = _Parser(prog=PROG, description="Import a floor-plan image and its ground-truth room segmentation "
                                        "image as a world (Stage .world, map_server .yaml, room labels).")
    ap.add_argument("map", nargs="?", help="floor-plan image (PNG; grey, colour or with alpha)")
    ap.add_argument("--gt", help="ground-truth segmentation image of the same size (white = rooms)")
    ap.add_argument("--resolution", default="0.05", help="metres per pixel (default 0.05, the IPA maps')")
    ap.add_argument("--out", help="output folder (single plan: DIR/<name>.*; --batch: CACHE/<name>/<name>.*, "
                                  "default %s)" % default_cache())
    ap.add_argument("--name", help="world name (default: the map file's name)")
    ap.add_argument("--batch", metavar="FOLDER", help="import every <name>.png with its <name>%s.png" % GT_SUFFIX)
    ap.add_argument("--force", action="store_true", help="--batch: re-import plans that are up to date")
    args = ap.parse_args(argv)
    try:
        args.resolution = float(args.resolution)
    except ValueError:
        ap.error("--resolution must be a number, got %r" % args.resolution)
    if not (math.isfinite(args.resolution) and args.resolution > 0):
        ap.error("--resolution must be > 0 [m/px], got %g" % args.resolution)
    if args.batch:
        if args.map or args.gt or args.name:
            ap.error("--batch FOLDER takes no MAP, --gt or --name")
    else:
        if not (args.map and args.gt and args.out):
            ap.error("give MAP --gt GT --out DIR, or --batch FOLDER")
        if args.force:
            ap.error("--force is for --batch")
    return args


def import_one(map_path, gt_path, resolution, out_dir, name=None, prog=PROG):
    """Import and write one plan into out_dir; returns its rooms-JSON document, None on failure."""
    try:
        world, notes = import_floorplan(map_path, gt_path, resolution, name)
    except FloorplanError as e:
        print("%s: %s" % (prog, e), file=sys.stderr)
        return None
    if _finish(prog, world, notes):
        return None
    try:
        f = world_bundle.write(out_dir, world, comment="%s imported by %s from %s (GT %s)" % (
            world.name, PROG, world.meta["source"], world.meta["ground_truth_source"]))
    except (OSError, IOError) as e:
        print("%s: cannot write %s: %s" % (prog, out_dir, e), file=sys.stderr)
        return None
    with open(f["rooms"]) as fh:
        return json.load(fh)


def describe(doc) -> str:
    return "%s: %.0f m2 free (%.0f m2 for the robot), %d GT rooms (%d segments under 1 m2 dropped), start (%.3f, %.3f)" % (
        doc["world"], doc["free_area_m2"], doc["robot_reachable_area_m2"], doc["n_rooms"],
        doc["gt_segments_dropped"], doc["start_pose"][0], doc["start_pose"][1])


def pairs(folder):
    """[(name, map, gt)] sorted by name, and the problems (a plan without GT, a GT without plan)."""
    maps, gts = {}, {}
    for path in sorted(glob.glob(os.path.join(folder, "*.png"))):
        stem = os.path.splitext(os.path.basename(path))[0]
        if stem.endswith(GT_SUFFIX):
            gts[stem[:-len(GT_SUFFIX)]] = path
        else:
            maps[stem] = path
    problems = ["%s has no %s%s.png beside it" % (maps[n], n, GT_SUFFIX) for n in sorted(set(maps) - set(gts))]
    problems += ["%s has no plan %s.png beside it" % (gts[n], n) for n in sorted(set(gts) - set(maps))]
    return [(n, maps[n], gts[n]) for n in sorted(set(maps) & set(gts))], problems


def up_to_date(out_dir, name, inputs, resolution):
    """The rooms JSON of a previous import when all its outputs are newer than the inputs, else None."""
    f = world_bundle.files(out_dir, name)
    try:
        oldest = min(os.path.getmtime(p) for p in f.values())
        if oldest <= max(os.path.getmtime(p) for p in inputs):
            return None
        with open(f["rooms"]) as fh:
            doc = json.load(fh)
    except (OSError, ValueError):
        return None
    if doc.get("generator") != PROG or abs(float(doc.get("resolution", -1)) - resolution) > 1e-12 \
            or doc.get("source") != os.path.abspath(inputs[0]):
        return None
    return doc


def index_row(doc, world_path):
    return {"name": doc["world"], "source_width_px": doc["source_size_px"][0],
            "source_height_px": doc["source_size_px"][1], "width_m": doc["extent_m"][0],
            "height_m": doc["extent_m"][1], "resolution": doc["resolution"], "free_area_m2": doc["free_area_m2"],
            "robot_reachable_area_m2": doc["robot_reachable_area_m2"], "start_x": doc["start_pose"][0],
            "start_y": doc["start_pose"][1], "start_yaw": doc["start_pose"][2], "gt_rooms": doc["n_rooms"],
            "gt_segments_dropped": doc["gt_segments_dropped"], "world": os.path.abspath(world_path)}


def write_index(path, rows):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=INDEX_COLUMNS)
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, path)


def inside_workspace(path) -> bool:
    ws = os.environ.get("EXPLORE_WS")
    if not ws:
        return False
    ws, path = os.path.realpath(ws), os.path.realpath(path)
    return path == ws or path.startswith(ws + os.sep)


def run_batch(args) -> int:
    folder, cache = args.batch, args.out or default_cache()
    if not os.path.isdir(folder):
        print("%s: --batch %s is not a folder" % (PROG, folder), file=sys.stderr)
        return 1
    plans, problems = pairs(folder)
    for p in problems:
        print("%s: %s" % (PROG, p), file=sys.stderr)
    if not plans:
        print("%s: no <name>.png with a <name>%s.png in %s" % (PROG, GT_SUFFIX, folder), file=sys.stderr)
        return 1
    if inside_workspace(cache):
        print("%s: warning: %s is inside the workspace; the worlds are derived from third-party plans "
              "(see the plans' licence): keep them out of git" % (PROG, cache), file=sys.stderr)
    try:
        os.makedirs(cache, exist_ok=True)
    except OSError as e:
        print("%s: cannot create %s: %s" % (PROG, cache, e), file=sys.stderr)
        return 1
    rows, failed, skipped = [], len(problems), 0
    for name, map_path, gt_path in plans:
        out_dir = os.path.join(cache, name)
        doc = None if args.force else up_to_date(out_dir, name, [map_path, gt_path], args.resolution)
        if doc is not None:
            skipped += 1
            print("%s (up to date)" % describe(doc))
        else:
            doc = import_one(map_path, gt_path, args.resolution, out_dir, name, prog="%s: %s" % (PROG, name))
            if doc is None:
                failed += 1
                continue
            print(describe(doc))
        rows.append(index_row(doc, world_bundle.files(out_dir, name)["world"]))
    index = os.path.join(cache, "index.csv")
    write_index(index, rows)
    print("%d plans in %s (%d imported, %d up to date, %d failed)" % (
        len(rows), index, len(rows) - skipped, skipped, failed))
    return 1 if failed else 0


def main(argv=None) -> int:
    try:
        args = parse_args(sys.argv[1:] if argv is None else argv)
    except UsageError as e:
        print("%s: %s" % (PROG, e), file=sys.stderr)
        return 1
    if args.batch:
        return run_batch(args)
    doc = import_one(args.map, args.gt, args.resolution, args.out, args.name)
    if doc is None:
        return 1
    print("%s -> %s" % (describe(doc), world_bundle.files(args.out, doc["world"])["world"]))
    return 0
