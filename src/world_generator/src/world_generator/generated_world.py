"""From generator parameters to a complete world (images, ground truth, metadata)."""
import math
from typing import Optional

from . import ground_truth_writer
from .area_fitting import build, fit_area
from .building_layout import BuildingParams
from .world_bundle import WorldData


def from_plan(name: str, plan, raster, extra: Optional[dict] = None) -> WorldData:
    doors = [{"center": [round(d.center[0], 3), round(d.center[1], 3)], "width": round(d.width, 3),
              "direction": [round(d.direction[0], 4), round(d.direction[1], 4)],
              "between": [int(d.between[0]), int(d.between[1])]} for d in plan.doors]
    meta = {"generator": "world_generator", "class": plan.complexity, "seed": plan.meta.get("seed"),
            "params": plan.meta.get("params"), "doors": doors}
    meta.update(extra or {})
    x, y, yaw = plan.start_pose
    return WorldData(name, raster.bitmap, raster.labels, raster.origin, raster.resolution,
                     (x, y, math.atan2(math.sin(yaw), math.cos(yaw))),
                     ground_truth_writer.room_entries(plan.regions), meta)


def generate(name: str, params: BuildingParams, seed: int, target_area_m2: Optional[float] = None,
             resolution: float = 0.05) -> WorldData:
    """A world for ``params`` and ``seed``; with a target area the corridor length is fitted first."""
    if target_area_m2:
        params, plan, raster, _ = fit_area(params, seed, target_area_m2, resolution=resolution)
    else:
        plan, raster, _ = build(params, seed, resolution)
    extra = {"target_area_m2": target_area_m2} if target_area_m2 else {}
    return from_plan(name, plan, raster, extra)
