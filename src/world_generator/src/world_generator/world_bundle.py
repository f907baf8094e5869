"""A world folder in the BRIEF contract: ``<name>.world``, ``<name>.png``, ``<name>.yaml``,
``<name>_rooms.png``, ``<name>_rooms.json`` and ``<name>_preview.png``; writing and reading it."""
import json
import os
from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

import cv2
import numpy as np
import yaml

from . import ground_truth_writer, map_yaml_writer, preview_image, stage_world_writer
from .free_space import footprint_reachable, free_area_m2, reachable_mask


@dataclass
class WorldData:
    name: str
    bitmap: np.ndarray
    labels: np.ndarray
    origin: Tuple[float, float]
    resolution: float
    start_pose: Tuple[float, float, float]
    rooms: List[Dict]
    meta: Dict

    def world_to_pixel(self, x, y):
        col = int(np.floor((x - self.origin[0]) / self.resolution))
        row = self.bitmap.shape[0] - 1 - int(np.floor((y - self.origin[1]) / self.resolution))
        return row, col

    @property
    def free(self) -> np.ndarray:
        return self.bitmap >= 128

    def start_pixel(self):
        return self.world_to_pixel(*self.start_pose[:2])

    def free_area_m2(self) -> float:
        return free_area_m2(self.free, self.start_pixel(), self.resolution)


def files(out_dir: str, name: str) -> Dict[str, str]:
    base = os.path.join(out_dir, name)
    return {"world": base + ".world", "bitmap": base + ".png", "yaml": base + ".yaml",
            "labels": base + "_rooms.png", "rooms": base + "_rooms.json", "preview": base + "_preview.png"}


def summary(data: WorldData, robot_radius: float = 0.2) -> Dict:
    """Figures for the README table and the JSON: free area, counts per kind, reachability."""
    start = data.start_pixel()
    reach = reachable_mask(data.free, start)
    robot = footprint_reachable(data.free, start, data.resolution, robot_radius)
    kinds = [r["kind"] for r in data.rooms]
    return {"free_area_m2": round(float(reach.sum()) * data.resolution ** 2, 1),
            "robot_reachable_area_m2": round(float(robot.sum()) * data.resolution ** 2, 1),
            "n_rooms": kinds.count("room"), "n_halls": kinds.count("hall"), "n_corridors": kinds.count("corridor")}


def write(out_dir: str, data: WorldData, comment: str = "") -> Dict[str, str]:
    """Write every file of the world into ``out_dir`` (created if needed)."""
    if data.bitmap.dtype != np.uint8 or data.bitmap.ndim != 2:
        raise ValueError("the bitmap must be a 2-D uint8 image")
    if data.labels.shape != data.bitmap.shape:
        raise ValueError("label image %s and bitmap %s differ in size" % (data.labels.shape, data.bitmap.shape))
    os.makedirs(out_dir, exist_ok=True)
    f = files(out_dir, data.name)
    if not cv2.imwrite(f["bitmap"], data.bitmap, [cv2.IMWRITE_PNG_COMPRESSION, 9]):
        raise IOError("cannot write %s" % f["bitmap"])
    ground_truth_writer.write_labels(f["labels"], data.labels)
    h, w = data.bitmap.shape
    stage_world_writer.write(f["world"], stage_world_writer.StageWorld(
        data.name, os.path.basename(f["bitmap"]), (w * data.resolution, h * data.resolution),
        data.origin, data.start_pose, comment=comment))
    map_yaml_writer.write(f["yaml"], os.path.basename(f["bitmap"]), data.resolution, data.origin)
    extra = dict(data.meta)
    extra["start_pose"] = [round(v, 4) for v in data.start_pose]
    extra.update(summary(data))
    ground_truth_writer.write_json(f["rooms"], ground_truth_writer.document(
        data.name, data.resolution, data.origin, data.rooms, extra))
    preview_image.write(f["preview"], preview_image.render(
        data.bitmap, data.labels, data.rooms, data.origin, data.resolution, data.start_pose))
    return f


def read(path: str) -> WorldData:
    """Load a world folder (or any file of it) written by ``write``."""
    if os.path.isdir(path):
        name = os.path.basename(os.path.normpath(path))
        out_dir = path
    else:
        out_dir, base = os.path.split(path)
        name = base.split(".")[0].replace("_rooms", "").replace("_preview", "")
    f = files(out_dir, name)
    for key in ("bitmap", "labels", "rooms", "yaml"):
        if not os.path.exists(f[key]):
            raise IOError("world %r: missing %s" % (name, f[key]))
    with open(f["rooms"]) as fh:
        doc = json.load(fh)
    with open(f["yaml"]) as fh:
        ymap = yaml.safe_load(fh)
    bitmap = cv2.imread(f["bitmap"], cv2.IMREAD_GRAYSCALE)
    labels = cv2.imread(f["labels"], cv2.IMREAD_UNCHANGED)
    if bitmap is None or labels is None:
        raise IOError("world %r: unreadable image" % name)
    meta = {k: v for k, v in doc.items() if k not in ("world", "resolution", "origin", "rooms", "start_pose",
                                                      "free_area_m2", "robot_reachable_area_m2",
                                                      "n_rooms", "n_halls", "n_corridors")}
    return WorldData(name, bitmap, labels, tuple(ymap["origin"][:2]), float(ymap["resolution"]),
                     tuple(doc["start_pose"]), doc["rooms"], meta)


def find_bundled(name: str, worlds_dir: Optional[str] = None) -> str:
    """Folder of bundled world ``name``: in ``worlds_dir``, else ``$EXPLORE_WORLDS``, else
    ``$EXPLORE_WS/worlds`` (set by env.sh), else the worlds/ of the repository this module is in."""
    base = worlds_dir or os.environ.get("EXPLORE_WORLDS") or \
        (os.path.join(os.environ["EXPLORE_WS"], "worlds") if os.environ.get("EXPLORE_WS") else None) or \
        os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "..", "worlds")
    return os.path.join(os.path.abspath(base), name)
