"""Maps saved while an episode explores, at 20/40/60/80/90/95 % explored (thesis Figs 6.38/6.39),
as map_server PGM + YAML files the layout CLI (rosrun map_analyzer layout MAP) reads."""
import os

SNAPSHOT_PCTS = (20, 40, 60, 80, 90, 95)
# map_saver's trinary encoding (free <= 25, occupied >= 65 of 0..100): free, occupied, unknown.
FREE, OCCUPIED, UNKNOWN = 254, 0, 205


class SnapshotSchedule:
    """Which thresholds an explored % newly crosses (each fires once)."""

    def __init__(self, thresholds=SNAPSHOT_PCTS):
        self.pending = sorted(float(t) for t in thresholds)

    def crossed(self, explored_pct):
        due = [t for t in self.pending if explored_pct >= t]
        self.pending = [t for t in self.pending if explored_pct < t]
        return due


def snapshot_name(threshold):
    return "map_%02d" % int(round(threshold))


def write_map(folder, name, width, height, resolution, origin_xy, data):
    """OccupancyGrid data (row 0 at the bottom, -1 unknown, 0..100) -> folder/name.pgm + name.yaml."""
    if width <= 0 or height <= 0 or len(data) != width * height:
        raise ValueError("map of %d x %d cells with %d values" % (width, height, len(data)))
    os.makedirs(folder, exist_ok=True)
    pixels = bytearray(width * height)
    for row in range(height):
        source = data[row * width:(row + 1) * width]
        target = (height - 1 - row) * width          # PGM rows go top-down
        for col, value in enumerate(source):
            pixels[target + col] = UNKNOWN if value < 0 else (OCCUPIED if value >= 65 else
                                                              (FREE if value <= 25 else UNKNOWN))
    image = os.path.join(folder, name + ".pgm")
    with open(image, "wb") as handle:
        handle.write(b"P5\n%d %d\n255\n" % (width, height))
        handle.write(bytes(pixels))
    with open(os.path.join(folder, name + ".yaml"), "w") as handle:
        handle.write("image: %s.pgm\nresolution: %r\norigin: [%r, %r, 0.0]\nnegate: 0\n"
                     "occupied_thresh: 0.65\nfree_thresh: 0.196\n" % (name, float(resolution),
                                                                       float(origin_xy[0]), float(origin_xy[1])))
    return image
