"""Stage 4 ``.world`` writer: floorplan model (bitmap, size, pose), a differential-drive
disc robot of radius 0.2 m and its 270-degree, 541-beam, 10 m ranger (the robot of doc/interfaces.md).

The floorplan is posed at the image centre, so world coordinates equal the map_server
coordinates of the same image with the YAML origin (the bottom-left corner).
"""
import math
from dataclasses import dataclass
from typing import Tuple

ROBOT_RADIUS = 0.2
LASER_RANGE = (0.0, 10.0)
LASER_FOV_DEG = 270.0
LASER_SAMPLES = 541


@dataclass
class StageWorld:
    name: str
    bitmap: str                     # file name, relative to the .world file
    size: Tuple[float, float]       # metres
    origin: Tuple[float, float]     # world position of the image's bottom-left corner
    start_pose: Tuple[float, float, float]  # x, y [m], yaw [rad]
    floor_height: float = 1.0
    comment: str = ""


def disc_block(radius: float, points: int = 16) -> str:
    """A regular polygon approximating the disc footprint (Stage blocks are polygons)."""
    pts = " ".join("point[%d] [%.4f %.4f]" % (k, radius * math.cos(2 * math.pi * k / points),
                                                radius * math.sin(2 * math.pi * k / points))
                   for k in range(points))
    return "block( points %d %s z [0 0.25] )" % (points, pts)


def render(world: StageWorld) -> str:
    w, h = world.size
    cx, cy = world.origin[0] + w / 2.0, world.origin[1] + h / 2.0
    x, y, yaw = world.start_pose
    header = "".join("# %s\n" % line for line in world.comment.splitlines()) if world.comment else ""
    return """{header}# Stage 4 world written by world_generator.
# World frame: bottom-left image corner at ({ox:.3f}, {oy:.3f}); the floorplan is centred on the image.

resolution 0.02
interval_sim 100

define sick_like ranger
(
  sensor( range [ {r0:.1f} {r1:.1f} ] fov {fov:.1f} samples {samples} )
  color "blue"
  size [ 0.06 0.06 0.08 ]
)

define disc_robot position
(
  size [ {d:.2f} {d:.2f} 0.25 ]
  origin [ 0 0 0 0 ]
  {block}
  drive "diff"
  gui_nose 1
  localization "odom"
  odom_error [ 0.01 0.01 0.0 0.01 ]
  sick_like( pose [ 0.0 0.0 0.0 0.0 ] )
)

define floorplan model
(
  color "gray30"
  boundary 0
  gui_nose 0
  gui_grid 0
  gui_outline 0
  gripper_return 0
  fiducial_return 0
  ranger_return 1.0
  obstacle_return 1
)

window
(
  size [ 800 600 ]
  center [ {cx:.3f} {cy:.3f} ]
  scale {scale:.2f}
)

floorplan
(
  name "{name}"
  bitmap "{bitmap}"
  size [ {w:.3f} {h:.3f} {fh:.2f} ]
  pose [ {cx:.3f} {cy:.3f} 0 0 ]
)

disc_robot
(
  name "robot"
  pose [ {x:.3f} {y:.3f} 0 {yaw:.2f} ]
)
""".format(header=header, ox=world.origin[0], oy=world.origin[1], r0=LASER_RANGE[0], r1=LASER_RANGE[1],
           fov=LASER_FOV_DEG, samples=LASER_SAMPLES, d=2 * ROBOT_RADIUS, block=disc_block(ROBOT_RADIUS),
           cx=cx, cy=cy, scale=min(800.0 / w, 600.0 / h), name=world.name, bitmap=world.bitmap,
           w=w, h=h, fh=world.floor_height, x=x, y=y, yaw=math.degrees(yaw))


def write(path: str, world: StageWorld) -> None:
    with open(path, "w") as f:
        f.write(render(world))
