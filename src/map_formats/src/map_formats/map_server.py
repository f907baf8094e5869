"""map_server maps: a YAML file naming an image, and map_server's trinary classification.

YAML keys (map_server's): `image` (relative to the YAML's folder), `resolution` (m/pixel, > 0), `origin`
([x, y, yaw] of the image's bottom-left pixel in the map frame), `negate` (0 or 1), `occupied_thresh` and
`free_thresh` (in [0, 1], default 0.65 / 0.196), `mode` (`trinary`, the default, or `scale`; `raw` stores
values, not occupancy, and is refused). Each pixel's occupancy is p = (255 − v) / 255 with v the mean of its
colour channels (v / 255 with negate); p > occupied_thresh is occupied (100), p < free_thresh free (0),
anything else unknown (−1). In `scale` mode the in-between pixels are graded occupancies; as a tri-state map
they are unknown too. Alpha is ignored, as map_server does.
"""
import math
import os
from dataclasses import dataclass

import numpy as np
import yaml

from .errors import MapFormatError
from .images import average_grey, read_image

OCCUPIED, FREE, UNKNOWN = 100, 0, -1
DEFAULT_OCCUPIED_THRESH = 0.65
DEFAULT_FREE_THRESH = 0.196
# Fewer pixels than this on a side cannot hold a room with its walls.
MIN_SIDE = 3


@dataclass(frozen=True)
class MapServerYaml:
    path: str                 # the YAML file
    image: str                # absolute path of the image
    resolution: float         # m per pixel
    origin: tuple             # (x, y, yaw) of the bottom-left pixel's corner, map frame
    negate: int = 0
    occupied_thresh: float = DEFAULT_OCCUPIED_THRESH
    free_thresh: float = DEFAULT_FREE_THRESH
    mode: str = "trinary"


def _number(doc, key, path, default=None):
    value = doc.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise MapFormatError("map YAML %s: %s must be a number, got %r" % (path, key, value))
    return float(value)


def read_yaml(path, resolution=None):
    """The YAML's fields, checked; `resolution` overrides the file's."""
    if not os.path.isfile(path):
        raise MapFormatError("map YAML %s: no such file" % path)
    try:
        with open(path, "rb") as f:
            doc = yaml.safe_load(f)
    except yaml.YAMLError as e:
        raise MapFormatError("map YAML %s: not valid YAML: %s" % (path, " ".join(str(e).split())))
    except OSError as e:
        raise MapFormatError("map YAML %s: %s" % (path, e.strerror))
    if not isinstance(doc, dict):
        raise MapFormatError("map YAML %s: expected a mapping with image, resolution and origin" % path)
    for key in ("image", "resolution", "origin"):
        if key not in doc:
            raise MapFormatError("map YAML %s: missing key %r" % (path, key))
    if not isinstance(doc["image"], str) or not doc["image"]:
        raise MapFormatError("map YAML %s: image must be a file name, got %r" % (path, doc["image"]))
    res = _number(doc, "resolution", path) if resolution is None else float(resolution)
    if res <= 0:
        raise MapFormatError("map YAML %s: resolution must be > 0, got %g" % (path, res))
    origin = doc["origin"]
    if (not isinstance(origin, (list, tuple)) or len(origin) != 3
            or any(isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) for v in origin)):
        raise MapFormatError("map YAML %s: origin must be three numbers [x, y, yaw], got %r" % (path, origin))
    negate = doc.get("negate", 0)
    if negate not in (0, 1) or isinstance(negate, float):
        raise MapFormatError("map YAML %s: negate must be 0 or 1, got %r" % (path, negate))
    occ = _number(doc, "occupied_thresh", path, DEFAULT_OCCUPIED_THRESH)
    free = _number(doc, "free_thresh", path, DEFAULT_FREE_THRESH)
    for key, value in (("occupied_thresh", occ), ("free_thresh", free)):
        if not 0.0 <= value <= 1.0:
            raise MapFormatError("map YAML %s: %s must be in [0, 1], got %g" % (path, key, value))
    if free >= occ:
        raise MapFormatError("map YAML %s: free_thresh (%g) must be below occupied_thresh (%g)" % (path, free, occ))
    mode = doc.get("mode", "trinary")
    if mode not in ("trinary", "scale"):
        raise MapFormatError("map YAML %s: mode %r is not supported (trinary or scale)" % (path, mode))
    image = doc["image"]
    if not os.path.isabs(image):
        image = os.path.join(os.path.dirname(os.path.abspath(path)), image)
    return MapServerYaml(os.path.abspath(path), image, res, tuple(float(v) for v in origin), int(negate), occ, free,
                         mode)


def occupancy(grey, negate=0, occupied_thresh=DEFAULT_OCCUPIED_THRESH, free_thresh=DEFAULT_FREE_THRESH):
    """int8 occupancy (100 / 0 / −1) of a grey image (0-255), same orientation; occupied is tested first."""
    v = np.asarray(grey, dtype=np.float64)
    p = v / 255.0 if negate else (255.0 - v) / 255.0
    out = np.full(v.shape, UNKNOWN, dtype=np.int8)
    out[p < free_thresh] = FREE
    out[p > occupied_thresh] = OCCUPIED
    return out


def read_image_occupancy(image_path, negate=0, occupied_thresh=DEFAULT_OCCUPIED_THRESH,
                         free_thresh=DEFAULT_FREE_THRESH):
    """Occupancy of an image file with row 0 at the bottom (the map frame's y up, REP 103)."""
    img = read_image(image_path)
    if min(img.shape[:2]) < MIN_SIDE:
        raise MapFormatError("image %s: %d x %d pixels is too small for a map" % (image_path, img.shape[1], img.shape[0]))
    return occupancy(average_grey(img), negate, occupied_thresh, free_thresh)[::-1].copy()


def load(path, resolution=None):
    """(MapServerYaml, occupancy with row 0 at the bottom) of a map_server YAML."""
    meta = read_yaml(path, resolution)
    try:
        data = read_image_occupancy(meta.image, meta.negate, meta.occupied_thresh, meta.free_thresh)
    except MapFormatError as e:
        raise MapFormatError("map YAML %s: %s" % (path, e))
    return meta, data
