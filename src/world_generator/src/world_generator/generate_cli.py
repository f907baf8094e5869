"""``rosrun world_generator generate``: seeded, reproducible building worlds.

    generate --bundled all|NAME[,NAME] [--worlds-dir DIR]     regenerate bundled worlds
    generate --table [--worlds-dir DIR]                       the worlds/README.md table
    generate --name N --class low|medium|high --shape straight|L|T|loop --seed S
             [--area M2 | --length M] [--rows A,B] [--halls N] [--nonconvex N]
             [--oblique P] [--chamfers N] [--rotate DEG] --out DIR
"""
import argparse
import os
import sys
import time

from . import world_bundle
from .building_layout import COMPLEXITIES, BuildingParams
from .bundled_worlds import RECIPES
from .corridor_skeletons import SHAPES
from .generated_world import generate
from .world_validation import validate
from .worlds_table import markdown


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="generate", description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bundled", help="regenerate bundled worlds: 'all' or comma-separated names (%s)"
                    % ", ".join(RECIPES))
    ap.add_argument("--table", action="store_true",
                    help="print the worlds/README.md table of the bundled worlds and exit")
    ap.add_argument("--worlds-dir", help="where bundled worlds go (default: the repository's worlds/)")
    ap.add_argument("--name", help="world name (files <name>.world, <name>.png, ...)")
    ap.add_argument("--class", dest="complexity", choices=COMPLEXITIES, default="low")
    ap.add_argument("--shape", choices=SHAPES, default="straight")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--area", type=float, help="target reachable free area [m^2] (fits the corridor length)")
    ap.add_argument("--length", type=float, default=40.0, help="total corridor length [m] when --area is absent")
    ap.add_argument("--rows", default="1,1", help="rows of rooms on each side of the corridor, e.g. 2,1")
    ap.add_argument("--center", choices=("rooms", "hall", "courtyard"), default="rooms",
                    help="loop only: what fills the space inside the corridor ring")
    ap.add_argument("--halls", type=int, default=0, help="halls made of merged rooms (class high)")
    ap.add_argument("--nonconvex", type=int, default=0, help="non-convex merged rooms (class high)")
    ap.add_argument("--oblique", type=float, default=0.0, help="share of slanted room walls, 0..1")
    ap.add_argument("--chamfers", type=int, default=0, help="building corners cut by oblique walls")
    ap.add_argument("--rotate", type=float, default=0.0, help="rotate the whole building [deg]")
    ap.add_argument("--resolution", type=float, default=0.05, help="bitmap resolution [m/px]")
    ap.add_argument("--out", help="output folder (the world's files go in OUT/<name>/)")
    args = ap.parse_args(argv)
    if not args.table and not args.bundled and not (args.name and args.out):
        ap.error("give --bundled, or --name and --out")
    return args


def main(argv=None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    if args.table:
        try:
            print(markdown(args.worlds_dir))
        except (IOError, KeyError) as e:
            print("generate: cannot read the bundled worlds: %s" % e, file=sys.stderr)
            return 1
        return 0
    jobs = []
    if args.bundled:
        names = list(RECIPES) if args.bundled == "all" else args.bundled.split(",")
        unknown = [n for n in names if n not in RECIPES]
        if unknown:
            print("generate: unknown bundled world(s) %s; known: %s" % (", ".join(unknown), ", ".join(RECIPES)),
                  file=sys.stderr)
            return 2
        for n in names:
            area, seed, params, desc = RECIPES[n]
            jobs.append((n, params, seed, area, world_bundle.find_bundled(n, args.worlds_dir), desc))
    else:
        try:
            rows = tuple(int(v) for v in args.rows.split(","))
            assert len(rows) == 2 and min(rows) >= 0
        except (ValueError, AssertionError):
            print("generate: --rows must be two non-negative integers like 2,1", file=sys.stderr)
            return 2
        params = BuildingParams(args.complexity, args.shape, args.length, rows=rows, center=args.center,
                                halls=args.halls, nonconvex=args.nonconvex, oblique_prob=args.oblique,
                                chamfers=args.chamfers, rotation_deg=args.rotate)
        jobs.append((args.name, params, args.seed, args.area, os.path.join(args.out, args.name), ""))
    for name, params, seed, area, out_dir, desc in jobs:
        t0 = time.time()
        try:
            world = generate(name, params, seed, area, args.resolution)
        except (ValueError, RuntimeError) as e:
            print("generate: %s: %s" % (name, e), file=sys.stderr)
            return 1
        problems = validate(world, area)
        if problems:
            print("generate: %s failed validation:\n  %s" % (name, "\n  ".join(problems)), file=sys.stderr)
            return 1
        comment = "%s (class %s, seed %d)%s" % (name, params.complexity, seed, ": " + desc if desc else "")
        world_bundle.write(out_dir, world, comment=comment)
        s = world_bundle.summary(world)
        print("%s: %.0f m2 free (target %s), %d rooms, %d halls, %d corridors, %dx%d px, %.1f s -> %s" % (
            name, s["free_area_m2"], "%.0f" % area if area else "-", s["n_rooms"], s["n_halls"], s["n_corridors"],
            world.bitmap.shape[1], world.bitmap.shape[0], time.time() - t0, out_dir))
    return 0
