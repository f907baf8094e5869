"""Sizing a generated building so its reachable free area matches a target (Table 6.1).

The corridor length is the size knob: free area grows about linearly with it
(quadratically for a loop, whose inner block grows too). A few damped fixed-point
steps with the same seed converge to within ``tolerance``; the closest plan is kept.
"""
import dataclasses

from .building_layout import BuildingParams, generate_plan
from .free_space import free_area_m2
from .plan_transforms import rebase
from .rasterization import rasterize


def build(params: BuildingParams, seed: int, resolution: float = 0.05):
    """Plan, raster and reachable free area [m^2] for one parameter set."""
    plan = rebase(generate_plan(params, seed), resolution)
    raster = rasterize(plan, resolution)
    area = free_area_m2(raster.bitmap == 255, raster.world_to_pixel(*plan.start_pose[:2]), resolution)
    return plan, raster, area


def initial_length(params: BuildingParams, target_m2: float) -> float:
    depth = (params.room_depth[0] + params.room_depth[1]) / 2.0
    band = sum(params.corridor_width) / 2.0 + depth * (params.rows[0] + params.rows[1])
    if params.shape == "loop":
        return (target_m2 * 10.0) ** 0.5 * 1.6
    return target_m2 / band


def fit_area(params: BuildingParams, seed: int, target_m2: float, tolerance: float = 0.01,
             resolution: float = 0.05, max_iter: int = 14):
    """(params with the fitted length, plan, raster, area) closest to ``target_m2``."""
    exponent = 0.5 if params.shape == "loop" else 1.0
    length = params.length if params.length > 0 else initial_length(params, target_m2)
    best = None
    for _ in range(max_iter):
        p = dataclasses.replace(params, length=round(length, 2))
        plan, raster, area = build(p, seed, resolution)
        err = abs(area - target_m2) / target_m2
        if best is None or err < best[0]:
            best = (err, p, plan, raster, area)
        if err <= tolerance:
            break
        length *= (target_m2 / max(area, 1.0)) ** exponent * 0.7 + 0.3
    return best[1:]
