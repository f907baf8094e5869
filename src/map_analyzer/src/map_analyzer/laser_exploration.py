"""Partial maps as an exploring robot's laser leaves them (for the evaluation of §4.3.2-4.3.4).

Growing the known part breadth-first from the start (`synthetic_maps.explore_mask`) knows
every room as a disc around the start: rooms are cut along a circle, never seen through a
door or down a corridor. A real exploration sees rooms from their doorways, corridors far
ahead, and leaves unseen corners behind furniture-free walls. Here a robot of radius
`robot_radius` follows a deterministic greedy frontier tour through the free space:

- it casts rays (range `laser_range`, field of view `fov_deg` centred on the heading, one ray
  per cell at full range) at the start, every `scan_step` metres of its path and at every goal;
  a ray marks every cell it crosses as known, up to and including the first wall cell;
- its goal is always the nearest (path length in the known free space it fits in) place within
  `approach` of a frontier cell (known free, 4-adjacent to unknown; frontier pieces shorter than
  `min_frontier` are ignored, as an exploration node ignores them);
- frontier cells still there after it reached them are given up (an unknown cell no ray can
  reach), so the tour ends.

The tour is planned on a grid of `plan_cell` metres (a block is passable when one of its cells
has `robot_radius` clearance; that cell is where the robot stands), the rays use the map's cells.
Snapshots of the known cells are kept when the known part of the free space reachable from the
start first reaches each requested fraction.
"""
import math
from dataclasses import dataclass, field

import cv2
import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra


@dataclass
class LaserTour:
    known: dict                           # requested fraction -> bool mask of known cells
    observed: dict                        # requested fraction -> fraction actually observed
    path: list = field(default_factory=list)   # scan positions (row, col)
    path_length: float = 0.0              # metres driven until the last snapshot (or the end)
    final_fraction: float = 0.0           # observed fraction at the end of the tour
    free_cells: int = 0                   # free cells reachable from the start (the denominator)


def ray_offsets(laser_range, resolution, fov_deg=360.0):
    """Rays of a scan: (angles relative to the heading, sample distances along a ray [cells]).

    Rays are a cell apart at full range (every cell in range is crossed by a ray), samples half
    a cell apart along a ray (a ray cannot step over a wall one cell thick).
    """
    r_cells = laser_range / resolution
    fov = math.radians(min(360.0, max(1.0, fov_deg)))
    n_rays = max(8, int(math.ceil(fov * r_cells)))
    if fov >= 2 * math.pi - 1e-9:
        ang = np.arange(n_rays) * (2 * math.pi / n_rays)
    else:
        ang = -fov / 2 + np.arange(n_rays) * (fov / max(1, n_rays - 1))
    t = np.arange(1, int(math.ceil(2 * r_cells)) + 1) * 0.5
    return ang, t, fov >= 2 * math.pi - 1e-9


_CACHE = {}


def _cell_offsets(rays, heading):
    ang, t, full = rays
    key = (ang.size, t.size, float(ang[0]), full, 0.0 if full else round(heading, 6))
    if key not in _CACHE:
        if len(_CACHE) > 64:
            _CACHE.clear()
        a = ang + (0.0 if full else heading)
        _CACHE[key] = (np.rint(np.sin(a)[:, None] * t[None, :]).astype(np.int32),
                       np.rint(np.cos(a)[:, None] * t[None, :]).astype(np.int32))
    return _CACHE[key]


def cast_scan(known, blocking, pos, rays, heading=0.0, chunk=40):
    """Mark the cells seen from `pos` (row, col) in `known` (in place); heading in radians
    from the column axis towards the row axis (only used with a field of view under 360 deg).
    Rays are followed `chunk` samples at a time and dropped once they hit a wall (most rays
    end within a few metres indoors)."""
    dr, dc = _cell_offsets(rays, heading)
    h, w = blocking.shape
    active = np.arange(dr.shape[0])
    for s0 in range(0, dr.shape[1], chunk):
        rr = pos[0] + dr[active, s0:s0 + chunk]
        cc = pos[1] + dc[active, s0:s0 + chunk]
        inside = (rr >= 0) & (rr < h) & (cc >= 0) & (cc < w)
        rr = np.clip(rr, 0, h - 1)
        cc = np.clip(cc, 0, w - 1)
        hit = blocking[rr, cc] | ~inside
        any_hit = hit.any(axis=1)
        first = np.where(any_hit, hit.argmax(axis=1), hit.shape[1])
        seen = (np.arange(hit.shape[1])[None, :] <= first[:, None]) & inside
        known[rr[seen], cc[seen]] = True
        active = active[~any_hit]
        if active.size == 0:
            break
    known[pos[0], pos[1]] = True


def _reachable_free(data, start):
    free = (data == 0).astype(np.uint8)
    _, lab = cv2.connectedComponents(free, connectivity=4)
    return lab == lab[start]


class _Planner:
    """Passable blocks of `k` x `k` cells, each with the cell the robot stands on."""

    def __init__(self, free_reach, resolution, robot_radius, plan_cell, start):
        self.k = k = max(1, int(round(plan_cell / resolution)))
        clear = cv2.distanceTransform(free_reach.astype(np.uint8), cv2.DIST_L2, 5)
        ok = free_reach & ((clear - 0.5) * resolution >= robot_radius)
        if not ok[start]:  # a start the disc does not fit: plan for a point robot
            ok = free_reach.copy()
            clear = free_reach.astype(np.float32)
        h, w = ok.shape
        H, W = -(-h // k), -(-w // k)
        score = np.full((H * k, W * k), -1.0, np.float32)
        score[:h, :w] = np.where(ok, clear, -1.0)
        blocks = score.reshape(H, k, W, k).transpose(0, 2, 1, 3).reshape(H, W, k * k)
        best = blocks.argmax(axis=2)
        self.passable = blocks.max(axis=2) >= 0
        bi, bj = np.mgrid[0:H, 0:W]
        self.cell_r = (bi * k + best // k).astype(np.int32)
        self.cell_c = (bj * k + best % k).astype(np.int32)
        self.shape = (H, W)
        self.resolution = resolution

    def block_of(self, rc):
        return rc[0] // self.k, rc[1] // self.k

    def plan(self, known_blocks, src, goals):
        """Dijkstra from block src over passable known blocks (8-connected) to the nearest goal
        block: (goal block or None, predecessors). The search radius grows from 4 m until a
        goal is in it (the nearest frontier is usually close; a full search costs more)."""
        H, W = self.shape
        usable = self.passable & known_blocks
        usable[src] = True
        idx = np.arange(H * W).reshape(H, W)
        rows, cols, wts = [], [], []
        for di, dj in ((0, 1), (1, 0), (1, 1), (1, -1)):
            j0, j1 = max(0, -dj), W - max(0, dj)
            m = usable[0:H - di, j0:j1] & usable[di:H, j0 + dj:j1 + dj]
            ia = idx[0:H - di, j0:j1][m]
            rows.append(ia)
            cols.append(ia + di * W + dj)
            wts.append(np.full(ia.size, math.hypot(di, dj)))
        r = np.concatenate(rows); c = np.concatenate(cols); wt = np.concatenate(wts)
        g = csr_matrix((wt, (r, c)), shape=(H * W, H * W))
        goal_idx = np.flatnonzero(goals.ravel() & usable.ravel())
        if goal_idx.size == 0:
            return None, None
        limit = 4.0 / (self.k * self.resolution)
        while True:
            dist, pred = dijkstra(g, directed=False, indices=src[0] * W + src[1], return_predecessors=True,
                                  limit=limit)
            d = dist[goal_idx]
            if np.isfinite(d).any():
                best = int(goal_idx[np.argmin(d)])
                return (best // W, best % W), pred
            if not np.isfinite(limit):
                return None, None
            limit = limit * 4.0 if limit < 1e4 else np.inf

    def path(self, pred, dst):
        H, W = self.shape
        node = dst[0] * W + dst[1]
        out = []
        while node >= 0:
            out.append((node // W, node % W))
            node = pred[node]
        return out[::-1]


def _frontier(known, free_known, min_cells):
    unknown = (~known).astype(np.uint8)
    near_unknown = cv2.dilate(unknown, np.array([[0, 1, 0], [1, 1, 1], [0, 1, 0]], np.uint8)) > 0
    fr = free_known & near_unknown
    if min_cells > 1 and fr.any():
        n, lab, stats, _ = cv2.connectedComponentsWithStats(fr.astype(np.uint8), connectivity=8)
        small = stats[:, cv2.CC_STAT_AREA] < min_cells
        small[0] = False
        fr &= ~small[lab]
    return fr


def greedy_frontier_tour(data, start, resolution, fractions=(0.3, 0.5, 0.7, 0.9), laser_range=10.0,
                         fov_deg=360.0, scan_step=0.5, robot_radius=0.2, plan_cell=0.1, approach=0.5,
                         min_frontier=0.15, max_goals=100000):
    """Run the tour on the true grid `data` (0 free, 100 wall, -1 unknown = solid) from `start`.

    Stops when the largest requested fraction is observed or no frontier is reachable.
    """
    start = (int(start[0]), int(start[1]))
    if data[start] != 0:
        raise ValueError("start cell is not free")
    blocking = data != 0
    free = data == 0
    reach = _reachable_free(data, start)
    n_free = int(reach.sum())
    planner = _Planner(reach, resolution, robot_radius, plan_cell, start)
    rays = ray_offsets(laser_range, resolution, fov_deg)
    known = np.zeros(data.shape, bool)
    given_up = np.zeros(data.shape, bool)
    wanted = sorted(set(float(f) for f in fractions))
    tour = LaserTour(known={}, observed={}, free_cells=n_free)
    appr = max(1, int(round(approach / resolution)))
    disc = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * appr + 1, 2 * appr + 1))
    min_cells = max(1, int(round(min_frontier / resolution)))

    def scan(pos, heading):
        cast_scan(known, blocking, pos, rays, heading)
        tour.path.append(pos)
        frac = float((known & reach).sum()) / max(1, n_free)
        while wanted and frac >= wanted[0] - 1e-12:
            f = wanted.pop(0)
            tour.known[f] = known.copy()
            tour.observed[f] = frac
        tour.final_fraction = frac

    pos = start
    scan(pos, 0.0)
    h, w = data.shape
    for _ in range(max_goals):
        if not wanted:
            break
        fr = _frontier(known, known & free, min_cells) & ~given_up
        if not fr.any():
            break
        goal_zone = cv2.dilate(fr.astype(np.uint8), disc) > 0
        # Block-level masks: a block is known when its standing cell is, a goal when that cell
        # is within `approach` of a frontier cell.
        kb = known[planner.cell_r.clip(0, h - 1), planner.cell_c.clip(0, w - 1)]
        gb = goal_zone[planner.cell_r.clip(0, h - 1), planner.cell_c.clip(0, w - 1)] & planner.passable & kb
        src = planner.block_of(pos)
        dst, pred = planner.plan(kb, src, gb)
        if dst is None:
            break
        route = planner.path(pred, dst)
        pts = [pos] + [(int(planner.cell_r[b]), int(planner.cell_c[b])) for b in route[1:]]
        carry = 0.0
        heading = 0.0
        for a, b in zip(pts[:-1], pts[1:]):
            seg = math.hypot(b[0] - a[0], b[1] - a[1]) * resolution
            heading = math.atan2(b[0] - a[0], b[1] - a[1])
            tour.path_length += seg
            carry += seg
            if carry >= scan_step:
                carry = 0.0
                scan(b, heading)
                if not wanted:
                    break
        pos = pts[-1]
        if not wanted:
            break
        scan(pos, heading)
        # Frontier cells near the goal that the scans there did not resolve are unreachable
        # by any ray from the places the robot fits: give them up, so the tour terminates.
        near = np.zeros(data.shape, np.uint8)
        cv2.circle(near, (int(pos[1]), int(pos[0])), appr + 2 * planner.k, 1, -1)
        given_up |= (near > 0) & _frontier(known, known & free, 1)
    return tour


def known_grid(data, known):
    """The true grid where known, unknown (-1) elsewhere."""
    out = np.full(data.shape, -1, dtype=np.int8)
    out[known] = data[known]
    return out
