"""rosrun exploration_experiments tail_breakdown EPISODE_DIR [--from PCT] [--world PATH]: what the goals chosen after
PCT % explored (default 99) were aimed at, from the episode's goals.csv and decisions.jsonl
(partial_map's doc/measurements/2026-12-18-exploration-tail.md).

Each goal: when chosen, explored %, the frontier's size (cells, m), the unknown cells behind it and the
pocket they belong to, whether the robot's disc reaches it, the visible unknown area, straight / path
distance, the explored % it added until it ended, and how it ended. With --world (a .world / .yaml) the
unknown cells 4-connected to the chosen frontier inside the decision's 41 x 41 crop are looked up in the
ground truth: how many of them are free space (0 = the frontier leads into a wall).

Classes (first that applies): unreachable (the disc does not get to it: seen through a gap narrower than
the robot), hole (at most 2 unknown cells behind it: a cell or two missing from a mapped wall), pocket
(an enclosed unknown region smaller than the 400-cell cap: the inside of a thick wall or the shadow of a
corner along a mapped wall), open (unknown space beyond the cap)."""
import argparse
import bisect
import collections
import csv
import json
import math
import os


def classify(row):
    if row.get("footprint_reachable") == "0":
        return "unreachable"
    if row.get("unknown_cells") and int(row["unknown_cells"]) <= 2:
        return "hole"
    if row.get("unknown_pocket_cells") and int(row["unknown_pocket_cells"]) < 400:
        return "pocket"
    return "open"


def crop_unknown_behind(crop):
    """Crop (row, col) of the unknown cells 4-connected to the chosen frontier's cells ('F')."""
    h, w = len(crop), len(crop[0]) if crop else 0
    queue = [(r, c) for r in range(h) for c in range(w) if crop[r][c] == "F"]
    seen, out = set(queue), []
    while queue:
        r, c = queue.pop()
        for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            n = (r + dr, c + dc)
            if n in seen or not (0 <= n[0] < h and 0 <= n[1] < w) or crop[n[0]][n[1]] != "?":
                continue
            seen.add(n)
            out.append(n)
            queue.append(n)
    return out


def first_seen(requests, t0, goal, radius=1.5):
    """When a frontier like the one of a goal chosen at t0 was first offered: among the goal requests before
    t0, the first with a kept frontier whose candidate lies within `radius` m of `goal`, and the shortest path
    from the robot to such a candidate at any of them. (None, None) when it is new."""
    first, nearest = None, None
    for e in requests:
        if e["sim_time_s"] >= t0 - 1e-6:
            break
        for f in e.get("frontiers", []):
            if f.get("dropped") or math.dist(f["candidate"], goal) > radius:
                continue
            if first is None:
                first = e["sim_time_s"]
            if f.get("path_m", -1) >= 0 and (nearest is None or f["path_m"] < nearest):
                nearest = f["path_m"]
    return first, nearest


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("episode")
    ap.add_argument("--from", dest="level", type=float, default=99.0, help="explored %% when chosen (default 99)")
    ap.add_argument("--world", help=".world or .yaml: check the unknown cells behind each frontier against the ground truth")
    ap.add_argument("--quiet", action="store_true", help="totals only")
    ap.add_argument("--first-seen", action="store_true",
                    help="per goal, when a frontier within 1.5 m of it was first offered and the shortest robot path to "
                         "one at any earlier request (pockets left behind)")
    ap.add_argument("--by-visible", action="store_true",
                    help="also total the goals by the unknown area visible from the goal (visible_unknown_m2)")
    args = ap.parse_args(argv)
    ts = list(csv.DictReader(open(os.path.join(args.episode, "timeseries.csv"))))
    times = [float(r["sim_time_s"]) for r in ts]
    pct = [float(r["explored_pct"]) for r in ts]
    dist = [float(r["distance_m"]) for r in ts]

    def at(t, series):
        return series[max(0, bisect.bisect_right(times, t) - 1)]

    goals = list(csv.DictReader(open(os.path.join(args.episode, "goals.csv"))))
    requests = []
    path = os.path.join(args.episode, "decisions.jsonl")
    if os.path.exists(path):
        requests = [e for e in map(json.loads, open(path)) if e["type"] == "goal_request" and e["action"] != "same_target"
                    and e["status"] == "GOAL"]
    by_time = {round(e["sim_time_s"], 2): e for e in requests}
    truth = None
    if args.world:
        from grid_tours.ground_truth_grid import load_ground_truth
        truth = load_ground_truth(args.world)
    summary = json.load(open(os.path.join(args.episode, "summary.json")))
    tail = [g for g in goals if g.get("chosen_explored_pct") and float(g["chosen_explored_pct"]) >= args.level]
    totals = collections.defaultdict(lambda: collections.Counter())
    bins = [0.0, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, float("inf")]
    by_visible = collections.defaultdict(lambda: collections.Counter())
    all_requests = []   # every goal request, same_target ones too: an offer is an offer
    if args.first_seen and os.path.exists(path):
        all_requests = [e for e in map(json.loads, open(path)) if e["type"] == "goal_request"]
    if not args.quiet:
        print("chosen_s  pct     cells  m    unk pocket reach vis_m2 straight path  +pct    s    outcome   class"
              + ("  free_behind" if truth else "") + ("  first_seen_s nearest_path_m" if args.first_seen else ""))
    for g in tail:
        t0, t1 = float(g["chosen_sim_time_s"]), float(g["sim_time_s"])
        cls = classify(g)
        free_behind = ""
        if truth is not None:
            e = by_time.get(round(t0, 2))
            if e and e["crop"] and truth.start:
                sx, sy, syaw = truth.start
                n_free = 0
                cells = crop_unknown_behind(e["crop"])
                for r, c in cells:
                    mx, my = e["goal"][0] + (c - 20) * 0.1, e["goal"][1] + (20 - r) * 0.1
                    wx = sx + math.cos(syaw) * mx - math.sin(syaw) * my
                    wy = sy + math.sin(syaw) * mx + math.cos(syaw) * my
                    row, col = truth.cell(wx, wy)
                    if 0 <= row < truth.free.shape[0] and 0 <= col < truth.free.shape[1] and truth.free[row, col]:
                        n_free += 1
                free_behind = "%d/%d" % (n_free, len(cells))
                totals[cls]["free_behind"] += n_free
                totals[cls]["unknown_behind"] += len(cells)
        gained = at(t1, pct) - at(t0, pct)
        if g.get("visible_unknown_m2"):
            v = float(g["visible_unknown_m2"])
            b = next(i for i in range(len(bins) - 1) if v < bins[i + 1])
            by_visible[b]["goals"] += 1
            by_visible[b]["seconds"] += t1 - t0
            by_visible[b]["pct_x1000"] += round(1000 * gained)
        k = totals[cls]
        k["goals"] += 1
        k[g["outcome"]] += 1
        k["seconds"] += t1 - t0
        k["metres"] += at(t1, dist) - at(t0, dist)
        k["pct_x1000"] += round(1000 * gained)
        seen = ""
        if args.first_seen:
            first, nearest = first_seen(all_requests, t0, (float(g["x"]), float(g["y"])))
            seen = "  %s %s" % ("-" if first is None else "%.1f" % first, "-" if nearest is None else "%.1f" % nearest)
        if not args.quiet:
            print("%8.1f %6.3f %5s %5s %4s %6s %5s %6s %8s %5s %+6.3f %5.0f %-9s %s %s%s" % (
                t0, float(g["chosen_explored_pct"]), g["frontier_cells"], g["frontier_size_m"], g["unknown_cells"],
                g["unknown_pocket_cells"], g["footprint_reachable"], g["visible_unknown_m2"], g["straight_distance_m"],
                g["path_distance_m"], gained, t1 - t0, g["outcome"], cls, free_behind, seen))
    print("\n%s: %s, ended at %.0f s (%s), %.3f %% explored, 99 %% at %s s; %d of %d goals chosen at >= %g %%" % (
        args.episode, summary["world"], summary["sim_time_s"], summary["termination"], summary["explored_pct"],
        summary["time_to_pct"]["99"], len(tail), len(goals), args.level))
    print("class        goals  preempted succeeded failed   sim_s  metres  +pct" + ("  free/unknown behind" if truth else ""))
    for cls in ("hole", "pocket", "unreachable", "open"):
        k = totals.get(cls)
        if not k:
            continue
        print("%-12s %5d %10d %9d %6d %7.0f %7.0f %5.3f%s" % (
            cls, k["goals"], k["preempted"], k["succeeded"], k["failed"], k["seconds"], k["metres"], k["pct_x1000"] / 1000.0,
            ("  %d/%d" % (k["free_behind"], k["unknown_behind"])) if truth else ""))
    if args.by_visible:
        print("visible from the goal   goals   sim_s   +pct")
        for b in sorted(by_visible):
            k = by_visible[b]
            print("[%5.2f, %5.2f) m^2     %5d %7.0f  %5.3f" % (bins[b], bins[b + 1], k["goals"], k["seconds"],
                                                          k["pct_x1000"] / 1000.0))
    return 0

