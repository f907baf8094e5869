"""Shared fixtures: small synthetic floor plans with known answers (no bundled worlds needed)."""
import os
import sys

import numpy as np
import pytest
from shapely.geometry import box

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))

from map_analyzer import Frontier, GridMap  # noqa: E402
from map_analyzer import synthetic_maps as sm  # noqa: E402
from map_analyzer.frontier_detection import detect_frontiers  # noqa: E402

RES = 0.1


def frontiers_of(data, res=RES, ids=None):
    """Frontiers of a grid (grid frame = map frame, origin 0) as pipeline Frontier objects."""
    fr = detect_frontiers(data == 0, data < 0)
    out = []
    for k, (r, c) in enumerate(fr):
        pts = np.column_stack([(c + 0.5) * res, (r + 0.5) * res])
        out.append(Frontier(ids[k] if ids else k, pts))
    return out


def frontier_near(frontiers, xy):
    """The frontier whose centroid is nearest xy."""
    return min(frontiers, key=lambda f: np.hypot(*(f.points.mean(axis=0) - xy)))


def unknown_box(data, xmin, ymin, xmax, ymax, res=RES):
    out = data.copy()
    out[int(round(ymin / res)):int(round(ymax / res)), int(round(xmin / res)):int(round(xmax / res))] = -1
    return out


@pytest.fixture
def two_rooms():
    plan = sm.FloorPlan([box(0, 0, 5, 5), box(5, 0, 10, 5)], [box(2.05, 4.9, 2.95, 5.1)], 0.2)
    # The door goes between the rooms, on the x = 5 wall.
    plan.doors = [box(4.9, 2.0, 5.1, 2.9)]
    data, lab, rooms = sm.render(plan, RES, 0.0, margin=1.0)
    return data, lab, rooms


def grid(data):
    return GridMap(data, RES)
