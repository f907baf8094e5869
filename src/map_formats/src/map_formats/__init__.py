"""The one Python reader of each map file format the tools share (ROS-free).

- `map_server`: map_server maps, a YAML file naming an image (trinary classification as map_server does);
- `stage_world`: the part of a Stage worldfile the Python tools need (floorplan bitmap and placement,
  robot pose, laser range), with Stage's own pixel rule;
- `images`: decoding an image file to 8-bit grey, shared by both.

Every reader raises `MapFormatError` with a one-line message naming the file and the problem. The
simulator has its own C++ loader (stage_like_sim/src/world/); both follow the same rules.
"""
from .errors import MapFormatError

__all__ = ["MapFormatError"]
