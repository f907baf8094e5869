"""rosrun exploration_experiments decision_table EPISODE_DIR [--world PATH] [--alpha A] [--gain-floor F]:
one row per goal request of an episode (decisions.jsonl) in EPISODE_DIR/decisions.csv, and totals.

What it answers (partial_map's doc/measurements/2026-12-18-decisions.md): how many frontiers were offered
and how many the strategy scored (for `layout`, the frontiers tied to a partial room, F' of thesis
§4.2.3, are those with a positive gain), where the chosen goal was and what gain the strategy gave it,
whether the goal was the strategy's own argmax or an on-the-way pickup (partial_map on_the_way_pickup.h),
which frontier `nearest` and an nbv-like rule would have chosen from the same frontiers, and, after the
fact, how much the explored share grew until the next request against the gain that was predicted.

The nbv-like rule is Eq. 4.1 with the logged `visible_m2` (one ray-cast view from the candidate at
laser range) as the gain, since the log keeps only the running strategy's own gain: for an nbv run it
approximates nbv's choice (nbv averages several views around the candidate), for a layout run it is
the choice without the layout. With --world, the share is turned into m^2 of the world's free space
reachable from the start, the denominator of explored_pct.
"""
import argparse
import csv
import json
import math
import os
import statistics

COLUMNS = ["sim_time_s", "explored_pct", "status", "offered", "dropped", "scored", "with_gain",
           "chosen_id", "chosen_path_m", "chosen_gain", "chosen_visible_m2", "chosen_utility",
           "strategy_argmax_id", "pickup", "nearest_id", "nearest_path_m", "nearest_scored", "nbv_like_id", "agrees_nearest", "agrees_nbv_like",
           "reversal", "revealed_pct", "revealed_m2", "revealed_over_gain"]


def _argmax(items, key):
    best = None
    for item in items:
        if best is None or key(item) > key(best):
            best = item
    return best


def nbv_like_choice(frontiers, alpha, gain_floor):
    """The frontier Eq. 4.1 / 4.3 would choose with visible_m2 as the gain (partial_map utility.h)."""
    reachable = [f for f in frontiers if f.get("reachable") and math.isfinite(f.get("path_m", math.inf))
                 and f.get("path_m", -1) >= 0]
    if not reachable:
        return None
    d_max = max(f["path_m"] for f in reachable)
    i_max = max(max(f["visible_m2"] for f in reachable), gain_floor)

    def utility(f):
        dn = (d_max - f["path_m"]) / d_max if d_max > 0 else 1.0
        gn = f["visible_m2"] / i_max if i_max > 0 else 0.0
        return alpha * dn + (1.0 - alpha) * gn
    return _argmax(reachable, utility)


def nearest_choice(frontiers):
    reachable = [f for f in frontiers if f.get("reachable") and f.get("path_m", -1) >= 0]
    return _argmax(reachable, lambda f: -f["path_m"]) if reachable else None


def heading(request):
    """Unit vector from the robot to the goal it was sent to, None without a goal."""
    robot, goal = request.get("robot"), request.get("goal")
    if request.get("chosen_frontier_id", -1) < 0 or not robot or not goal:
        return None
    dx, dy = goal[0] - robot[0], goal[1] - robot[1]
    norm = math.hypot(dx, dy)
    return (dx / norm, dy / norm) if norm > 0 else None


# A goal sent at more than 120 degrees from the previous one's direction turns the robot back.
REVERSAL_COSINE = -0.5


def decision_rows(requests, alpha=0.5, gain_floor=10.0, free_area_m2=None):
    """One dict per goal request (COLUMNS); `requests` are decisions.jsonl's goal_request records in order."""
    rows = []
    previous = None
    for k, r in enumerate(requests):
        direction = heading(r)
        reversal = ""
        if direction is not None and previous is not None:
            reversal = int(direction[0] * previous[0] + direction[1] * previous[1] < REVERSAL_COSINE)
        if direction is not None:
            previous = direction
        offered = [f for f in r.get("frontiers", []) if not f.get("dropped")]
        scored = [f for f in offered if f.get("evaluated")]
        chosen = next((f for f in offered if f["id"] == r.get("chosen_frontier_id")), None)
        argmax = _argmax(scored, lambda f: f.get("utility", 0.0))
        near, like = nearest_choice(offered), nbv_like_choice(offered, alpha, gain_floor)
        nxt = requests[k + 1]["explored_pct"] if k + 1 < len(requests) else None
        revealed = None if nxt is None else nxt - r["explored_pct"]
        revealed_m2 = None if revealed is None or free_area_m2 is None else revealed / 100.0 * free_area_m2
        ratio = None
        if chosen is not None and revealed_m2 is not None and chosen.get("gain", 0) > 0:
            ratio = revealed_m2 / chosen["gain"]
        rows.append({
            "sim_time_s": r["sim_time_s"], "explored_pct": r["explored_pct"], "status": r.get("status", ""),
            "offered": len(offered), "dropped": len(r.get("frontiers", [])) - len(offered), "scored": len(scored),
            "with_gain": sum(1 for f in scored if f.get("gain", 0) > 0),
            "chosen_id": chosen["id"] if chosen else "", "chosen_path_m": chosen["path_m"] if chosen else "",
            "chosen_gain": chosen.get("gain", "") if chosen else "",
            "chosen_visible_m2": chosen.get("visible_m2", "") if chosen else "",
            "chosen_utility": chosen.get("utility", "") if chosen else "",
            "strategy_argmax_id": argmax["id"] if argmax else "",
            "pickup": int(bool(chosen and argmax and chosen["id"] != argmax["id"])),
            "nearest_id": near["id"] if near else "", "nearest_path_m": near["path_m"] if near else "",
            # 0: the strategy did not score the nearest frontier (for `layout`, it is outside F')
            "nearest_scored": int(bool(near and near.get("evaluated"))) if near else "",
            "nbv_like_id": like["id"] if like else "",
            "agrees_nearest": int(bool(chosen and near and chosen["id"] == near["id"])),
            "agrees_nbv_like": int(bool(chosen and like and chosen["id"] == like["id"])),
            "reversal": reversal,
            "revealed_pct": "" if revealed is None else round(revealed, 4),
            "revealed_m2": "" if revealed_m2 is None else round(revealed_m2, 3),
            "revealed_over_gain": "" if ratio is None else round(ratio, 3),
        })
    return rows


def totals(rows):
    """The figures the command prints: counts and medians over the requests that sent a goal."""
    goals = [r for r in rows if r["chosen_id"] != ""]
    if not goals:
        return {"requests": len(rows), "goals": 0}
    ratios = [r["revealed_over_gain"] for r in goals if r["revealed_over_gain"] != ""]
    return {
        "requests": len(rows), "goals": len(goals),
        "pickups": sum(r["pickup"] for r in goals),
        "agrees_nearest": sum(r["agrees_nearest"] for r in goals) / len(goals),
        "agrees_nbv_like": sum(r["agrees_nbv_like"] for r in goals) / len(goals),
        "median_offered": statistics.median(r["offered"] for r in goals),
        "median_with_gain": statistics.median(r["with_gain"] for r in goals),
        "median_chosen_path_m": statistics.median(r["chosen_path_m"] for r in goals),
        "reversals": sum(1 for r in goals if r["reversal"] == 1) / len(goals),
        "nearest_not_scored": sum(1 for r in goals if r["nearest_scored"] == 0) / len(goals),
        "median_extra_path_m": statistics.median(r["chosen_path_m"] - r["nearest_path_m"] for r in goals
                                                 if r["nearest_path_m"] != ""),
        "median_revealed_over_gain": statistics.median(ratios) if ratios else None,
    }


def read_requests(episode):
    path = os.path.join(episode, "decisions.jsonl")
    if not os.path.isfile(path):
        raise SystemExit("decision_table: %s has no decisions.jsonl (an episode folder of `experiment`)" % episode)
    requests = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                record = json.loads(line)
            except ValueError as error:
                raise SystemExit("decision_table: %s line %d is not JSON (%s)" % (path, number, error))
            if record.get("type") == "goal_request":
                requests.append(record)
    return requests


def reachable_free_area_m2(world_path):
    """Free area reachable from the start: the denominator of the runs' explored_pct."""
    from scipy import ndimage
    from grid_tours.ground_truth_grid import load_ground_truth
    truth = load_ground_truth(world_path)
    labels, _ = ndimage.label(truth.free)
    if truth.start is None:
        return truth.free_area_m2
    row, col = truth.cell(truth.start[0], truth.start[1])
    label = labels[row, col] if 0 <= row < labels.shape[0] and 0 <= col < labels.shape[1] else 0
    if label == 0:
        return truth.free_area_m2
    return float((labels == label).sum()) * truth.resolution ** 2


def write_decision_table(episode, world_path=None, alpha=0.5, gain_floor=10.0, out=None, strict=False):
    """Writes decisions.csv of a finished episode and returns the totals; None when the episode has no
    decision log. The runner calls it with strict False: a damaged log or an unreadable world never fails
    an episode (the world only costs the m^2 columns); the command (strict) reports them."""
    if not strict and not os.path.isfile(os.path.join(episode, "decisions.jsonl")):
        return None
    free = None
    if world_path:
        try:
            free = reachable_free_area_m2(world_path)
        except Exception as error:
            if strict:
                raise SystemExit("decision_table: cannot read the world %s: %s" % (world_path, error))
    try:
        rows = decision_rows(read_requests(episode), alpha, gain_floor, free)
    except SystemExit:
        if strict:
            raise
        return None
    with open(out or os.path.join(episode, "decisions.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    return totals(rows)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("episode")
    ap.add_argument("--world", help=".world or .yaml of the episode: revealed area in m^2")
    ap.add_argument("--alpha", type=float, help="α of the nbv-like rule (default: the episode's summary.json)")
    ap.add_argument("--gain-floor", type=float, default=10.0, help="Eq. 4.3 floor of the nbv-like rule (m^2)")
    ap.add_argument("--out", help="CSV to write (default EPISODE_DIR/decisions.csv)")
    args = ap.parse_args(argv)
    alpha = args.alpha
    if alpha is None:
        try:
            alpha = float(json.load(open(os.path.join(args.episode, "summary.json")))["alpha"])
        except (OSError, ValueError, KeyError):
            alpha = 0.5
    if not 0.0 <= alpha <= 1.0:
        raise SystemExit("decision_table: --alpha must be in [0, 1], got %g" % alpha)
    out = args.out or os.path.join(args.episode, "decisions.csv")
    summary = write_decision_table(args.episode, args.world, alpha, args.gain_floor, out, strict=True)
    print("%s: %s" % (args.episode, ", ".join("%s %s" % (k, round(v, 3) if isinstance(v, float) else v)
                                               for k, v in summary.items())))
    print("wrote " + out)
    return 0
