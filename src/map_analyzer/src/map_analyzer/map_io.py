"""Read a map_server map (YAML + image) or a bare image into a GridMap (SPEC §7).

Pixels are classified as map_server does (trinary mode): p = (255 - v) / 255 (or v / 255
with negate), occupied when p > occupied_thresh, free when p < free_thresh, else unknown.
Colour images are averaged over their colour channels, alpha ignored. Image row 0 is the
top, so rows are flipped to the grid's bottom-up order.
"""
import os

import cv2
import numpy as np
import yaml

from .grid_map import GridMap, MapError


def classify_image(img, negate=0, occupied_thresh=0.65, free_thresh=0.196):
    if img.ndim == 3:
        img = img[:, :, :3].mean(axis=2) if img.shape[2] >= 3 else img[:, :, 0]
    v = img.astype(float)
    if v.max() > 255:  # 16-bit image: scale to 8 bits like a viewer would
        v = v / 257.0
    p = v / 255.0 if negate else (255.0 - v) / 255.0
    data = np.full(v.shape, -1, dtype=np.int8)
    data[p > occupied_thresh] = 100
    data[p < free_thresh] = 0
    return data[::-1].copy()


def _read_image(path):
    if not os.path.isfile(path):
        raise MapError("map image not found: %s" % path)
    img = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if img is None or img.size == 0:
        raise MapError("cannot read map image: %s" % path)
    return img


def load_map(path, resolution=None):
    """Load MAP (YAML or image). For an image, `resolution` [m/px] is required."""
    if not os.path.isfile(path):
        raise MapError("map file not found: %s" % path)
    if path.lower().endswith((".yaml", ".yml")):
        try:
            with open(path) as f:
                meta = yaml.safe_load(f)
        except yaml.YAMLError as e:
            raise MapError("malformed map YAML %s: %s" % (path, str(e).splitlines()[0]))
        if not isinstance(meta, dict) or "image" not in meta or "resolution" not in meta:
            raise MapError("map YAML %s needs 'image' and 'resolution'" % path)
        img_path = meta["image"]
        if not os.path.isabs(img_path):
            img_path = os.path.join(os.path.dirname(os.path.abspath(path)), img_path)
        origin = meta.get("origin", [0.0, 0.0, 0.0])
        try:
            res = float(resolution if resolution is not None else meta["resolution"])
            origin = [float(v) for v in origin] + [0.0] * (3 - len(origin))
            negate = int(meta.get("negate", 0))
            occ = float(meta.get("occupied_thresh", 0.65))
            free = float(meta.get("free_thresh", 0.196))
        except (TypeError, ValueError):
            raise MapError("map YAML %s has a non-numeric resolution/origin/threshold" % path)
        data = classify_image(_read_image(img_path), negate, occ, free)
        return GridMap(data, res, tuple(origin[:3]))
    if resolution is None:
        raise MapError("--resolution is required for an image map")
    data = classify_image(_read_image(path))
    return GridMap(data, float(resolution), (0.0, 0.0, 0.0))
