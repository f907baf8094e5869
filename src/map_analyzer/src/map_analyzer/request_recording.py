"""Recording and loading of layout-service requests (doc/measurements/2026-12-18-layout-latency.md).

The node (`layout_service`, `~record_dir`) writes one file pair per call, so a change of the
pipeline can be measured on the maps an exploration really sent, without re-running it:

- `<dir>/req_<seq>.npz`: the OccupancyGrid as int8 (`data`, rows x cols, row 0 at the origin),
  `resolution`, `origin` (x, y, yaw) and the frontiers (`frontier_ids`, `frontier_sizes` and
  `frontier_points`, all points of all frontiers concatenated, map frame [m]); compressed
  (an explored 0.1 m map of a 3000 m^2 building is a few tens of kB);
- `<dir>/req_<seq>.json`: what the call cost and where it waited: per-step seconds (the
  pipeline's steps of §4.3 plus the node's decode / encode / markers), queueing (seconds spent
  waiting for an earlier call of this node to finish, calls already in progress on arrival),
  the map's age (ROS time at arrival minus the map's stamp), map size in cells, free area,
  number of frontiers, rooms answered and the error, if any.

ROS-free: the node passes the decoded GridMap and pipeline Frontiers.
"""
import glob
import json
import os

import numpy as np

from .grid_map import GridMap
from .pipeline import Frontier

FORMAT = 1


def session_dir(record_dir, name):
    """A fresh folder under `record_dir` for one node's recordings (several episodes may
    record into one `record_dir` at the same time, as in a sweep with --jobs 2)."""
    path = os.path.join(record_dir, name)
    k = 0
    while True:
        cand = path if k == 0 else "%s_%d" % (path, k)
        try:
            os.makedirs(cand)
            return cand
        except FileExistsError:
            k += 1


def map_stats(grid, frontiers):
    """Size of the request: cells, known cells, free area [m^2], frontiers and their points."""
    d = grid.data
    res = grid.resolution
    return {"rows": int(d.shape[0]), "cols": int(d.shape[1]), "cells": int(d.size),
            "known_cells": int(np.count_nonzero(d >= 0)),
            "free_area_m2": round(float(np.count_nonzero(d == 0)) * res * res, 3),
            "frontiers": len(frontiers),
            "frontier_points": int(sum(len(np.asarray(f.points).reshape(-1, 2)) for f in frontiers))}


def save_request(directory, seq, grid, frontiers, meta):
    """Write request `seq` (grid, frontiers) and its metadata dict; returns the .npz path."""
    pts = [np.asarray(f.points, dtype=float).reshape(-1, 2) for f in frontiers]
    base = os.path.join(directory, "req_%06d" % seq)
    np.savez_compressed(
        base + ".npz", data=np.ascontiguousarray(grid.data, dtype=np.int8),
        resolution=np.float64(grid.resolution), origin=np.asarray(grid.origin, dtype=np.float64),
        frontier_ids=np.asarray([int(f.id) for f in frontiers], dtype=np.int64),
        frontier_sizes=np.asarray([len(p) for p in pts], dtype=np.int64),
        frontier_points=np.concatenate(pts) if pts else np.zeros((0, 2)))
    out = {"format": FORMAT, "seq": int(seq)}
    out.update(map_stats(grid, frontiers))
    out.update(meta)
    tmp = base + ".json.tmp"
    with open(tmp, "w") as f:
        json.dump(out, f, indent=1, sort_keys=True)
    os.replace(tmp, base + ".json")  # a replay never reads half a file of a running node
    return base + ".npz"


def load_request(npz_path):
    """(GridMap, [Frontier], metadata dict) of one recorded request."""
    with np.load(npz_path) as z:
        grid = GridMap(z["data"], float(z["resolution"]), tuple(float(v) for v in z["origin"]))
        ids, sizes, pts = z["frontier_ids"], z["frontier_sizes"], z["frontier_points"]
    ends = np.cumsum(sizes)
    frontiers = [Frontier(int(i), pts[e - n:e].copy()) for i, n, e in zip(ids, sizes, ends)]
    meta_path = npz_path[:-len(".npz")] + ".json"
    meta = {}
    if os.path.isfile(meta_path):
        with open(meta_path) as f:
            meta = json.load(f)
    return grid, frontiers, meta


def recorded_requests(directory):
    """The .npz files of a recording folder (and its session subfolders), in call order."""
    files = glob.glob(os.path.join(directory, "req_*.npz")) + \
        glob.glob(os.path.join(directory, "*", "req_*.npz"))
    return sorted(files)
