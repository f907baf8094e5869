"""map_server YAML of a world bitmap (map_server's defaults: trinary, negate 0, 0.65 / 0.196)."""
from typing import Tuple


def render(image: str, resolution: float, origin: Tuple[float, float]) -> str:
    return ("image: {image}\nresolution: {res}\norigin: [{ox:.4f}, {oy:.4f}, 0.0]\n"
            "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n").format(
                image=image, res=resolution, ox=origin[0], oy=origin[1])


def write(path: str, image: str, resolution: float, origin: Tuple[float, float]) -> None:
    with open(path, "w") as f:
        f.write(render(image, resolution, origin))
