"""``rosrun world_generator import_map`` and ``import_houseexpo``: other maps as worlds.

    import_map MAP.yaml --name N --out DIR [--labels ROOMS.png [--rooms ROOMS.json]] [--unknown wall|free] [--start X,Y[,YAW]]
    import_houseexpo HOUSE.json --name N --out DIR [--resolution 0.05] [--start X,Y[,YAW]]

Both write DIR/<name>/ in the bundled-world format and exit non-zero with a one-line
reason on bad input. Problems that do not prevent a usable world (a room the robot cannot
reach, a narrow opening) are printed as warnings.
"""
import argparse
import os
import sys

from . import world_bundle
from .houseexpo_importer import HouseExpoError, import_houseexpo
from .imported_world import parse_pose
from .map_yaml_importer import MapImportError, import_map
from .world_validation import check_borders, check_labels, check_reachability, check_start


def _common(ap):
    ap.add_argument("--name", help="world name (default: the input file's name)")
    ap.add_argument("--out", required=True, help="output folder; files go to OUT/<name>/")
    ap.add_argument("--start", help="robot start pose X,Y[,YAW] in world metres/radians "
                                    "(default: the most open free point)")


def _finish(prog, world, notes) -> int:
    fatal = check_borders(world) + check_start(world)
    if fatal:
        print("%s: %s" % (prog, "; ".join(fatal)), file=sys.stderr)
        return 1
    for note in notes + check_labels(world) + check_reachability(world):
        print("%s: warning: %s" % (prog, note), file=sys.stderr)
    return 0


def _write(prog, args, world, notes) -> int:
    rc = _finish(prog, world, notes)
    if rc:
        return rc
    out_dir = os.path.join(args.out, world.name)
    world_bundle.write(out_dir, world, comment="%s imported by %s from %s" % (world.name, prog, world.meta["source"]))
    s = world_bundle.summary(world)
    print("%s: %.0f m2 free, %d rooms, %d halls, %d corridors -> %s" % (
        world.name, s["free_area_m2"], s["n_rooms"], s["n_halls"], s["n_corridors"], out_dir))
    return 0


def import_map_main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="import_map", description="Import a map_server map (YAML + image) as a world.")
    ap.add_argument("map", help="map_server YAML")
    _common(ap)
    ap.add_argument("--labels", help="16-bit room-label PNG on the map's pixel grid (0 = no room)")
    ap.add_argument("--rooms", help="ground-truth JSON giving each label's kind (room, corridor, hall)")
    ap.add_argument("--unknown", choices=("wall", "free"), default="wall", help="what unknown pixels become")
    args = ap.parse_args(sys.argv[1:] if argv is None else argv)
    name = args.name or os.path.splitext(os.path.basename(args.map))[0]
    try:
        start = parse_pose(args.start) if args.start else None
        world, notes = import_map(args.map, name, start, args.labels, args.unknown, args.rooms)
    except (MapImportError, ValueError) as e:
        print("import_map: %s" % e, file=sys.stderr)
        return 2
    return _write("import_map", args, world, notes)


def import_houseexpo_main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="import_houseexpo", description="Import a HouseExpo JSON floor plan as a world.")
    ap.add_argument("json", help="HouseExpo floor plan (.json)")
    _common(ap)
    ap.add_argument("--resolution", type=float, default=0.05, help="bitmap resolution [m/px]")
    args = ap.parse_args(sys.argv[1:] if argv is None else argv)
    name = args.name or os.path.splitext(os.path.basename(args.json))[0]
    if args.resolution <= 0:
        print("import_houseexpo: --resolution must be > 0", file=sys.stderr)
        return 2
    try:
        start = parse_pose(args.start) if args.start else None
        world, notes = import_houseexpo(args.json, name, args.resolution, start=start)
    except (HouseExpoError, ValueError) as e:
        print("import_houseexpo: %s" % e, file=sys.stderr)
        return 2
    return _write("import_houseexpo", args, world, notes)
