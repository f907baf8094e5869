"""The oracle bound of a world: with the full map known, a short tour that sees every
reachable free cell within laser range; its time at the robot's maximum speed is the yardstick
for the strategies' times (ratio strategy / oracle).

Viewpoints: reachable cells on a lattice (plus the start); each sees what a 360° laser of the
world's range sees from it (viewpoint_visibility); a greedy set cover picks viewpoints until
every coverable cell is seen (viewpoint_set_cover); nearest neighbour + 2-opt orders them from
the start (grid_tours.tour) on shortest-path lengths of the robot-inflated grid (grid_tours.grid_graph).

It is a reference, not a proven lower bound: it ignores what is seen while driving and rotation
time (both make it longer than needed) and knows the map, sees 360° and drives at full speed
everywhere (which make it shorter than any real run).
"""
import hashlib
import json
import os
import time

import numpy as np
from scipy import ndimage

from grid_tours.grid_graph import GridGraph, reachable_from, traversable_cells
from grid_tours.tour import short_tour
from exploration_experiments.oracle.viewpoint_set_cover import greedy_cover
from exploration_experiments.oracle.viewpoint_visibility import VisibilityCaster

# Robot of the cross-package contract: disc of radius 0.2 m.
ROBOT_RADIUS_M = 0.2
# Top linear speed of the planner's local controller (stage_like_sim planner ~max_vel_x).
ROBOT_MAX_SPEED_M_S = 0.5
VIEWPOINT_SPACING_M = 0.5
MAX_VIEWPOINT_CANDIDATES = 2500


def target_cells(free, start_cell):
    """Free cells 4-connected to the start through free space: what the explored % counts."""
    labels, _ = ndimage.label(free)
    return labels == labels[start_cell]


def candidate_cells(reachable, spacing_cells, start_cell, max_candidates):
    spacing = max(1, spacing_cells)
    while True:
        lattice = np.zeros_like(reachable)
        lattice[::spacing, ::spacing] = True
        cells = [tuple(c) for c in np.argwhere(reachable & lattice)]
        if len(cells) <= max_candidates:
            break
        spacing += 1
    if start_cell in cells:
        cells.remove(start_cell)
    return [start_cell] + cells, spacing


def compute_oracle(grid, start=None, robot_radius=ROBOT_RADIUS_M, max_speed=ROBOT_MAX_SPEED_M_S,
                   spacing_m=VIEWPOINT_SPACING_M, max_candidates=MAX_VIEWPOINT_CANDIDATES):
    """Oracle of a GroundTruthGrid from `start` (x, y[, yaw], world frame; default the world's robot pose)."""
    began = time.monotonic()
    start = start or grid.start
    if start is None:
        raise ValueError("the world gives no robot pose; pass --start X,Y,YAW")
    start_cell = grid.cell(start[0], start[1])
    rows, cols = grid.free.shape
    if not (0 <= start_cell[0] < rows and 0 <= start_cell[1] < cols):
        raise ValueError("the start (%.2f, %.2f) is outside the map" % (start[0], start[1]))
    reachable, snapped = reachable_from(traversable_cells(grid.free, grid.resolution, robot_radius), start_cell)
    targets = target_cells(grid.free, snapped)
    target_id = -np.ones(grid.free.size, dtype=np.int64)
    flat_targets = np.flatnonzero(targets)
    target_id[flat_targets] = np.arange(len(flat_targets))
    candidates, spacing = candidate_cells(reachable, int(round(spacing_m / grid.resolution)), snapped,
                                          max_candidates)
    caster = VisibilityCaster(grid.free, grid.laser_range / grid.resolution)
    sets = []
    for row, col in candidates:
        ids = target_id[caster.visible(row, col)]
        sets.append(ids[ids >= 0])
    coverable = np.zeros(len(flat_targets), dtype=bool)
    for ids in sets:
        coverable[ids] = True
    picked, covered = greedy_cover(sets[1:], len(flat_targets), initially_covered=sets[0])
    tour_cells = [candidates[0]] + [candidates[i + 1] for i in picked]
    distances = GridGraph(reachable, grid.resolution).pairwise(tour_cells)
    if not np.isfinite(distances).all():
        raise RuntimeError("a viewpoint is disconnected from the start (grid graph bug)")
    order, length = short_tour(distances, 0)
    return {
        "viewpoints": len(tour_cells),
        "target_cells": int(len(flat_targets)),
        "unseeable_cells": int((~coverable).sum()),
        "seen_pct": 100.0 * float(covered.sum()) / max(1, len(flat_targets)),
        "length_m": float(length),
        "time_s": float(length) / max_speed,
        "tour": [list(grid.point(*tour_cells[i])) for i in order],
        "start": [float(start[0]), float(start[1])],
        "parameters": {"robot_radius_m": robot_radius, "max_speed_m_s": max_speed,
                       "laser_range_m": grid.laser_range, "resolution_m": grid.resolution,
                       "viewpoint_spacing_m": spacing * grid.resolution, "candidates": len(candidates)},
        "compute_s": round(time.monotonic() - began, 3),
    }


def cached_oracle(world_path, grid, cache_dir, start=None):
    """compute_oracle, stored in cache_dir/<world stem>-<hash>.json (keyed by file contents and start)."""
    digest = hashlib.sha1()
    with open(world_path, "rb") as handle:
        digest.update(handle.read())
    digest.update(grid.free.tobytes())
    digest.update(repr((start, ROBOT_RADIUS_M, ROBOT_MAX_SPEED_M_S, VIEWPOINT_SPACING_M)).encode())
    os.makedirs(cache_dir, exist_ok=True)
    path = os.path.join(cache_dir, "%s-%s.json" % (os.path.splitext(os.path.basename(world_path))[0],
                                                   digest.hexdigest()[:12]))
    if os.path.isfile(path):
        try:
            with open(path) as handle:
                return json.load(handle)
        except ValueError:
            pass
    result = compute_oracle(grid, start)
    with open(path, "w") as handle:
        json.dump(result, handle, indent=1)
    return result
