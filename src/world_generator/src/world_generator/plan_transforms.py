"""Rigid transforms of a whole floor plan (the "rotated building" option) and re-basing it
so the image's bottom-left corner sits at the world origin."""
import math

from shapely import affinity
from shapely.geometry import LineString

from .floor_plan import Door, FloorPlan, Region, Wall


def _xy(p, c, s, dx, dy):
    return (c * p[0] - s * p[1] + dx, s * p[0] + c * p[1] + dy)


def transform(plan: FloorPlan, angle_rad: float, dx: float, dy: float) -> FloorPlan:
    """Rotate about the world origin by ``angle_rad`` then translate by (dx, dy)."""
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    matrix = [c, -s, s, c, dx, dy]
    regions = [Region(r.id, r.kind, affinity.affine_transform(r.polygon, matrix)) for r in plan.regions]
    walls = [Wall(LineString([_xy(p, c, s, dx, dy) for p in w.segment.coords]), w.thickness, w.between)
             for w in plan.walls]
    doors = [Door(_xy(d.center, c, s, dx, dy), (c * d.direction[0] - s * d.direction[1],
                                                 s * d.direction[0] + c * d.direction[1]),
                  d.width, d.wall_thickness, d.between) for d in plan.doors]
    x, y, yaw = plan.start_pose
    sx, sy = _xy((x, y), c, s, dx, dy)
    yaw = math.atan2(math.sin(yaw + angle_rad), math.cos(yaw + angle_rad))
    return FloorPlan(regions, walls, doors, (sx, sy, yaw), plan.complexity, dict(plan.meta))


def wall_bounds(plan: FloorPlan):
    """Bounding box of every wall including its thickness (square caps)."""
    xs0, ys0, xs1, ys1 = [], [], [], []
    for w in plan.walls:
        b = w.segment.buffer(w.thickness / 2.0, cap_style="square", join_style="mitre").bounds
        xs0.append(b[0]), ys0.append(b[1]), xs1.append(b[2]), ys1.append(b[3])
    return min(xs0), min(ys0), max(xs1), max(ys1)


def rotate_building(plan: FloorPlan, angle_deg: float) -> FloorPlan:
    return transform(plan, math.radians(angle_deg), 0.0, 0.0)


def rebase(plan: FloorPlan, resolution: float) -> FloorPlan:
    """Translate so the wall bounding box starts at (0, 0), on the pixel grid."""
    x0, y0, _, _ = wall_bounds(plan)
    dx = -math.floor(x0 / resolution) * resolution
    dy = -math.floor(y0 / resolution) * resolution
    return transform(plan, 0.0, dx, dy)
