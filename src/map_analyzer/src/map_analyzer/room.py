"""A room of the layout: a set of faces plus what the later steps learn about it."""
from dataclasses import dataclass, field


@dataclass
class Room:
    faces: set
    partial: bool = False
    frontier: int = -1               # index into the request's frontier list, -1 none
    from_frontier: bool = False      # created from external faces (§4.3.3), not by DBSCAN
    observed_faces: set = field(default_factory=set)  # faces before the geometric prediction
    predicted: bool = False
    polygon: object = None           # shapely Polygon, grid metres
    observed_polygon: object = None
    real_area: float = 0.0
    external_area: float = 0.0
