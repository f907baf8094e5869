"""Read a map_server map (YAML + image) or a bare image into a GridMap (doc/interfaces.md, `layout`).

The reading and map_server's trinary classification are map_formats.map_server's, shared with
world_generator and the experiment harness; this module only makes a GridMap of them and turns their
errors into MapError, which the CLI and the service report in one line.
"""
import os

import numpy as np
from map_formats import MapFormatError, map_server
from map_formats.images import average_grey

from .grid_map import GridMap, MapError


def classify_image(img, negate=0, occupied_thresh=0.65, free_thresh=0.196):
    """Occupancy (100 / 0 / −1) of decoded image pixels, flipped so row 0 is the image's bottom row."""
    img = np.asarray(img)
    if img.ndim == 2:
        img = img[:, :, None]
    if img.dtype == np.uint16:
        img = (img >> 8).astype(np.uint8)
    return map_server.occupancy(average_grey(img), negate, occupied_thresh, free_thresh)[::-1].copy()


def load_map(path, resolution=None):
    """Load MAP (YAML or image). For an image, `resolution` [m/px] is required."""
    try:
        if path.lower().endswith((".yaml", ".yml")):
            meta, data = map_server.load(path, resolution)
            return GridMap(data, meta.resolution, meta.origin)
        if not os.path.isfile(path):
            raise MapError("map file %s: no such file" % path)
        if resolution is None:
            raise MapError("--resolution is required for an image map")
        return GridMap(map_server.read_image_occupancy(path), float(resolution), (0.0, 0.0, 0.0))
    except MapFormatError as e:
        raise MapError(str(e))
