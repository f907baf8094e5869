"""The floor-plan data model shared by generation, rasterisation and the writers.

A floor plan is a tiling of the building footprint into regions (rooms, corridors,
halls), the walls that separate them (one segment per straight piece of a shared
boundary, with its own thickness) and the doors cut through interior walls.
Coordinates are world metres (REP 103: x right, y up).
"""
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

from shapely.geometry import LineString, Polygon

ROOM = "room"
CORRIDOR = "corridor"
HALL = "hall"
KINDS = (ROOM, CORRIDOR, HALL)


@dataclass
class Region:
    """One ground-truth region; ``id`` is its value in the room-label image."""
    id: int
    kind: str
    polygon: Polygon


@dataclass
class Wall:
    """A straight wall centred on ``segment``; ``between`` holds the region ids (0 = outside)."""
    segment: LineString
    thickness: float
    between: Tuple[int, int]


@dataclass
class Door:
    """An opening of ``width`` metres centred on ``center`` in the wall along ``direction``."""
    center: Tuple[float, float]
    direction: Tuple[float, float]
    width: float
    wall_thickness: float
    between: Tuple[int, int]


@dataclass
class FloorPlan:
    regions: List[Region]
    walls: List[Wall]
    doors: List[Door]
    start_pose: Tuple[float, float, float]  # x, y [m], yaw [rad] in the world frame
    complexity: str = "low"
    meta: Dict[str, object] = field(default_factory=dict)

    def region(self, region_id: int) -> Optional[Region]:
        for r in self.regions:
            if r.id == region_id:
                return r
        return None

    def count(self, kind: str) -> int:
        return sum(1 for r in self.regions if r.kind == kind)
