"""The worlds/README.md table, computed from the bundled worlds' files (never typed by hand)."""
import os

from . import world_bundle
from .bundled_worlds import RECIPES

TABLE_6_1 = {"env01": 1420, "env02": 1000, "env03": 3410, "env04": 1270, "env05": 1740,
             "env06": 2820, "env07": 3180, "env08": 2150, "env09": 1940, "env10": 1800}


def rows(worlds_dir=None):
    out = []
    for name, (_, _, params, desc) in RECIPES.items():
        folder = world_bundle.find_bundled(name, worlds_dir)
        w = world_bundle.read(folder)
        s = world_bundle.summary(w)
        h, wpx = w.bitmap.shape
        size = sum(os.path.getsize(p) for p in world_bundle.files(folder, name).values())
        out.append({"name": name, "class": w.meta["class"], "free": s["free_area_m2"], "table": TABLE_6_1.get(name),
                    "robot": s["robot_reachable_area_m2"], "rooms": s["n_rooms"], "halls": s["n_halls"],
                    "corridors": s["n_corridors"], "doors": len(w.meta.get("doors", [])),
                    "size_m": (wpx * w.resolution, h * w.resolution), "bytes": size, "desc": desc})
    return out


def markdown(worlds_dir=None) -> str:
    lines = ["| name | class | free area [m²] | Table 6.1 [m²] | robot-reachable [m²] | rooms | halls | corridors "
             "| doors | extent [m] | files [KB] | layout |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    total = 0
    for r in rows(worlds_dir):
        total += r["bytes"]
        table = "%d (%+.1f %%)" % (r["table"], 100.0 * (r["free"] - r["table"]) / r["table"]) if r["table"] else "-"
        lines.append("| %s | %s | %.0f | %s | %.0f | %d | %d | %d | %d | %.1f x %.1f | %.0f | %s |" % (
            r["name"], r["class"], r["free"], table, r["robot"], r["rooms"], r["halls"], r["corridors"], r["doors"],
            r["size_m"][0], r["size_m"][1], r["bytes"] / 1024.0, r["desc"]))
    lines.append("")
    lines.append("Total size of the bundled worlds' files: %.0f KB." % (total / 1024.0))
    return "\n".join(lines)
