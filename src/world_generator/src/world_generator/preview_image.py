"""Preview PNG of a world: rooms coloured by kind and id, walls black, doors visible as gaps,
the start pose as a red arrow, region ids written at their centres. Downscaled to ``max_px``."""
import math

import cv2
import numpy as np
from shapely.geometry import Polygon

KIND_TINT = {"corridor": (200, 200, 200), "hall": (120, 200, 255), "room": None}


def render(bitmap: np.ndarray, labels: np.ndarray, rooms, origin, resolution, start_pose, max_px=900):
    h, w = bitmap.shape
    rng = np.random.default_rng(0)
    palette = rng.integers(90, 240, size=(int(labels.max()) + 1, 3)).astype(np.uint8)
    kinds = {r["id"]: r["kind"] for r in rooms}
    for k, kind in kinds.items():
        if KIND_TINT.get(kind):
            palette[k] = KIND_TINT[kind]
    palette[0] = (255, 255, 255)
    img = palette[labels]
    img[bitmap < 128] = (0, 0, 0)
    scale = min(1.0, max_px / float(max(h, w)))
    img = cv2.resize(img, (max(1, int(w * scale)), max(1, int(h * scale))), interpolation=cv2.INTER_NEAREST)

    def to_px(x, y):
        return (int((x - origin[0]) / resolution * scale), int((h - (y - origin[1]) / resolution) * scale))
    for r in rooms:
        if len(r["polygon"]) < 3:
            continue
        inside = Polygon(r["polygon"]).representative_point()
        u, v = to_px(inside.x, inside.y)
        cv2.putText(img, str(r["id"]), (u - 6, v + 4), cv2.FONT_HERSHEY_SIMPLEX, 0.35, (40, 40, 40), 1, cv2.LINE_AA)
    x, y, yaw = start_pose
    p0 = to_px(x, y)
    p1 = to_px(x + 1.5 * math.cos(yaw), y + 1.5 * math.sin(yaw))
    cv2.circle(img, p0, max(2, int(0.2 / resolution * scale)), (0, 0, 255), -1)
    cv2.arrowedLine(img, p0, p1, (0, 0, 255), 2, tipLength=0.35)
    return img


def write(path, img) -> None:
    if not cv2.imwrite(path, img, [cv2.IMWRITE_PNG_COMPRESSION, 9]):
        raise IOError("cannot write %s" % path)
