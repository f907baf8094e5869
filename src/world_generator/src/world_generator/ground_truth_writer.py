"""Ground-truth room segmentation: the 16-bit label PNG and ``<name>_rooms.json`` (BRIEF contract)."""
import json
from typing import Dict, List, Optional

import cv2
import numpy as np


def room_entries(regions) -> List[Dict]:
    out = []
    for r in regions:
        ring = [[round(x, 3), round(y, 3)] for x, y in list(r.polygon.exterior.coords)[:-1]]
        out.append({"id": int(r.id), "kind": r.kind, "polygon": ring, "area_m2": round(r.polygon.area, 2)})
    return out


def document(name: str, resolution: float, origin, rooms: List[Dict], extra: Optional[Dict] = None) -> Dict:
    doc = {"world": name, "resolution": resolution, "origin": [round(origin[0], 4), round(origin[1], 4)],
           "rooms": rooms}
    doc.update(extra or {})
    return doc


def dumps(doc: Dict) -> str:
    """JSON with one room (and one door) per line: small files that still diff well."""
    lines = []
    for key, value in doc.items():
        if isinstance(value, list) and value and isinstance(value[0], dict):
            items = ",\n".join("  " + json.dumps(v, separators=(",", ":")) for v in value)
            lines.append("%s: [\n%s\n ]" % (json.dumps(key), items))
        else:
            lines.append("%s: %s" % (json.dumps(key), json.dumps(value, separators=(",", ":"))))
    return "{\n " + ",\n ".join(lines) + "\n}\n"


def write_json(path: str, doc: Dict) -> None:
    with open(path, "w") as f:
        f.write(dumps(doc))


def write_labels(path: str, labels: np.ndarray) -> None:
    if labels.dtype != np.uint16:
        raise ValueError("the room-label image must be uint16, got %s" % labels.dtype)
    if not cv2.imwrite(path, labels, [cv2.IMWRITE_PNG_COMPRESSION, 9]):
        raise IOError("cannot write %s" % path)
