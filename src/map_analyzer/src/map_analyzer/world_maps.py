"""Maps of a world with its ground truth, as the evaluation and the benchmark need: a bundled
world (`worlds/<name>/`) or a folder holding `<name>.yaml` and `<name>_rooms.png` (a floor
plan imported by world_generator's import_floorplan), optionally resampled, rotated, made noisy
(gmapping-like) and partially explored, breadth-first from the start (`explored`) or by a
simulated laser along a greedy frontier tour (`laser_explored`, see laser_exploration). Only
free cells reachable from the start are known (as after a real exploration), so an unreachable
white area outside the building is not."""
import os

import cv2
import numpy as np

from . import laser_exploration, map_transforms, synthetic_maps
from .grid_map import GridMap, MapError
from .map_io import load_map


class WorldMaps:
    def __init__(self, world, resolution=None, rotate=0.0, noise_seed=None, start=None):
        yaml_path, label_path = self._paths(world)
        g = load_map(yaml_path)
        labels = cv2.imread(label_path, cv2.IMREAD_UNCHANGED)
        if labels is None or labels.shape[:2] != g.data.shape:
            raise MapError("label image %s missing or not on the map's pixel grid" % label_path)
        labels = labels[::-1].astype(np.int32)
        factor = 1 if resolution is None else max(1, int(round(resolution / g.resolution)))
        data, labels = map_transforms.downsample(g.data, labels, factor)
        self.resolution = g.resolution * factor
        self.name = os.path.basename(yaml_path)[:-len(".yaml")]
        if start is not None:  # world (map-frame) metres -> cell before rotation
            start = (int((start[1] - g.origin[1]) / self.resolution),
                     int((start[0] - g.origin[0]) / self.resolution))
        data, labels = self._rotate_with_start(data, labels, rotate, start)
        if noise_seed is not None:
            data = synthetic_maps.add_gmapping_noise(data, np.random.default_rng(noise_seed))
            labels = labels.copy()
            labels[data != 0] = 0
        self.data, self.labels = data, labels
        if not (0 <= self.start[0] < data.shape[0] and 0 <= self.start[1] < data.shape[1]) \
                or data[self.start] != 0:
            raise MapError("start cell %s is not free" % (self.start,))

    @staticmethod
    def _paths(world):
        if os.path.isdir(world):
            name = os.path.basename(os.path.normpath(world))
            base = os.path.join(world, name)
        elif world.endswith((".yaml", ".world")) and os.path.isfile(world):
            base = world.rsplit(".", 1)[0]  # <name>.yaml or <name>.world beside <name>_rooms.png
        else:
            here = os.path.dirname(os.path.abspath(__file__))
            for root in (os.environ.get("EXPLORE_WS", ""), os.path.join(here, "..", "..", "..", ".."), "."):
                cand = os.path.join(root, "worlds", world, world)
                if os.path.isfile(cand + ".yaml"):
                    base = cand
                    break
            else:
                raise MapError("world %s not found (give a folder or a bundled name)" % world)
        return base + ".yaml", base + "_rooms.png"

    def _rotate_with_start(self, data, labels, degrees, start):
        marker = np.zeros(data.shape, np.int32)
        if start is None:
            ids, cnt = np.unique(labels[labels > 0], return_counts=True)
            if ids.size == 0:
                raise MapError("ground truth has no rooms")
            rr, cc = np.nonzero(labels == ids[np.argmax(cnt)])
            k = np.argmin(np.hypot(rr - rr.mean(), cc - cc.mean()))
            start = (rr[k], cc[k])
        marker[start] = 1
        if degrees:
            data, labels = map_transforms.rotate(data, labels, degrees)
            _, mark = map_transforms.rotate(np.zeros(marker.shape, np.int8), marker, degrees)
            ys, xs = np.nonzero(mark)
            start = (int(ys[0]), int(xs[0])) if ys.size else start
            if data[start] != 0:  # nearest free cell of the same room
                rr, cc = np.nonzero(data == 0)
                k = np.argmin(np.hypot(rr - start[0], cc - start[1]))
                start = (int(rr[k]), int(cc[k]))
        self.start = (int(start[0]), int(start[1]))
        return data, labels

    def explored(self, fraction):
        """Grid of the map `fraction` explored from the start (1.0: the reachable part)."""
        if not hasattr(self, "_order"):
            self._order = synthetic_maps.bfs_order(self.data, self.start)
        return GridMap(synthetic_maps.explore_mask(self.data, self.start, fraction, order=self._order),
                       self.resolution)

    def laser_explored(self, fractions, **tour_args):
        """{fraction: (grid, observed fraction)} from one greedy frontier tour with a simulated
        laser (laser_exploration.greedy_frontier_tour; keyword arguments go to it). A fraction
        the tour never reaches is missing from the result."""
        tour = laser_exploration.greedy_frontier_tour(self.data, self.start, self.resolution,
                                                      fractions=fractions, **tour_args)
        self.tour = tour
        return {f: (GridMap(laser_exploration.known_grid(self.data, tour.known[f]), self.resolution),
                    tour.observed[f]) for f in fractions if f in tour.known}
