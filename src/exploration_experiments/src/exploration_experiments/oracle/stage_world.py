"""Reading what the oracle needs from a Stage 4 .world file: the floorplan bitmap and its placement,
the robot's start pose and the laser range (Stage's own syntax: includes, `define` macros, nested models).

Stage places the bitmap scaled to the model's `size`, centred on its `pose`; poses are
[x y z yaw] with yaw in degrees.
"""
import math
import os
import re
from dataclasses import dataclass

TOKEN = re.compile(r'"[^"]*"|\[|\]|\(|\)|[^\s\[\]()"#]+|#[^\n]*')
BASE_TYPES = {"model", "position", "ranger", "laser", "camera", "blobfinder", "fiducial", "gripper", "actuator"}


class WorldFormatError(ValueError):
    pass


@dataclass
class StageWorld:
    path: str
    bitmap: str                  # absolute path of the floorplan image
    size: tuple                  # (sx, sy) metres
    pose: tuple                  # (x, y) of the bitmap's centre, world frame
    robot_pose: tuple            # (x, y, yaw rad), or None when no position model
    laser_range: float           # metres (default 10 when the world sets none)

    @property
    def origin(self):
        """World coordinates of the bitmap's bottom-left corner."""
        return (self.pose[0] - self.size[0] / 2.0, self.pose[1] - self.size[1] / 2.0)


def _tokens(path, seen=None):
    seen = seen if seen is not None else set()
    path = os.path.abspath(path)
    if path in seen:
        raise WorldFormatError("%s: include cycle" % path)
    seen.add(path)
    try:
        text = open(path).read()
    except OSError as error:
        raise WorldFormatError("cannot read %s: %s" % (path, error.strerror))
    raw = [t for t in TOKEN.findall(text) if not t.startswith("#")]
    out, index = [], 0
    while index < len(raw):
        if raw[index] == "include" and index + 1 < len(raw) and raw[index + 1].startswith('"'):
            included = os.path.join(os.path.dirname(path), raw[index + 1].strip('"'))
            out.extend(_tokens(included, seen))
            index += 2
            continue
        out.append((raw[index], path))
        index += 1
    return out


def _value(tokens, index):
    """Parse one value (word/number/string or [list]) at tokens[index]; return (value, next index)."""
    token = tokens[index][0]
    if token == "[":
        items, index = [], index + 1
        while index < len(tokens) and tokens[index][0] != "]":
            item, index = _value(tokens, index)
            items.append(item)
        if index >= len(tokens):
            raise WorldFormatError("unterminated [ list")
        return items, index + 1
    if token.startswith('"'):
        return token.strip('"'), index + 1
    return token, index + 1


def _block(tokens, index):
    """Parse `( key value ... child ( ... ) ... )` starting after '('; return (props, children, next)."""
    props, children = {}, []
    while index < len(tokens) and tokens[index][0] != ")":
        key = tokens[index][0]
        if index + 1 < len(tokens) and tokens[index + 1][0] == "(":
            sub_props, sub_children, index = _block(tokens, index + 2)
            children.append((key, sub_props, sub_children))
            continue
        if index + 1 >= len(tokens):
            raise WorldFormatError("property %r has no value" % key)
        props[key], index = _value(tokens, index + 1)
    if index >= len(tokens):
        raise WorldFormatError("unbalanced parentheses")
    return props, children, index + 1


def parse(path):
    """The top-level items: (defines {name: (parent, props, children)}, instances [(type, props, children)])."""
    tokens = _tokens(path)
    defines, instances, index = {}, [], 0
    while index < len(tokens):
        word = tokens[index][0]
        if word == "define":
            if index + 3 >= len(tokens) or tokens[index + 3][0] != "(":
                raise WorldFormatError("%s: malformed define near %r" % (tokens[index][1], word))
            name, parent = tokens[index + 1][0], tokens[index + 2][0]
            props, children, index = _block(tokens, index + 4)
            defines[name] = (parent, props, children)
        elif index + 1 < len(tokens) and tokens[index + 1][0] == "(":
            props, children, index = _block(tokens, index + 2)
            instances.append((word, props, children))
        else:
            if index + 1 >= len(tokens):
                raise WorldFormatError("%s: dangling %r at the end" % (tokens[index][1], word))
            _, index = _value(tokens, index + 1)     # a global property (resolution, interval_sim, ...)
    return defines, instances


def _resolve(kind, props, children, defines, depth=0):
    """Base type, and props/children with the macros' defaults underneath the instance's own."""
    if depth > 50:
        raise WorldFormatError("define chain too deep at %r" % kind)
    if kind in defines:
        parent, d_props, d_children = defines[kind]
        base, merged, merged_children = _resolve(parent, d_props, d_children, defines, depth + 1)
        merged = dict(merged)
        merged.update(props)
        return base, merged, list(merged_children) + list(children)
    return kind, dict(props), list(children)


def _floats(value, count, what):
    try:
        numbers = [float(v) for v in value]
    except (TypeError, ValueError):
        raise WorldFormatError("%s must be a list of numbers, got %r" % (what, value))
    if len(numbers) < count:
        raise WorldFormatError("%s needs %d numbers, got %r" % (what, count, value))
    return numbers


def _laser_range(children, defines):
    for kind, props, sub in children:
        base, props, sub = _resolve(kind, props, sub, defines)
        if base in ("ranger", "laser"):
            for s_kind, s_props, _ in sub:
                if s_kind == "sensor" and "range" in s_props:
                    return _floats(s_props["range"], 2, "ranger range")[1]
            if "range_max" in props:
                return float(props["range_max"])
            if "range" in props:
                return _floats(props["range"], 2, "ranger range")[1]
        found = _laser_range(sub, defines)
        if found:
            return found
    return None


def load_stage_world(path):
    defines, instances = parse(path)
    floorplan = robot = None
    laser_range = None
    for kind, props, children in instances:
        base, props, children = _resolve(kind, props, children, defines)
        if "bitmap" in props and floorplan is None:
            floorplan = props
        if base == "position" and robot is None:
            robot = props
            laser_range = _laser_range(children, defines)
    if floorplan is None:
        raise WorldFormatError("%s: no model with a bitmap (floorplan)" % path)
    bitmap = os.path.join(os.path.dirname(os.path.abspath(path)), floorplan["bitmap"])
    if not os.path.isfile(bitmap):
        raise WorldFormatError("%s: floorplan bitmap %s does not exist" % (path, bitmap))
    size = _floats(floorplan.get("size", []), 2, "floorplan size")
    pose = _floats(floorplan.get("pose", [0, 0, 0, 0]), 2, "floorplan pose")
    robot_pose = None
    if robot is not None:
        p = _floats(robot.get("pose", [0, 0, 0, 0]), 4, "robot pose")
        robot_pose = (p[0], p[1], math.radians(p[3]))
    return StageWorld(os.path.abspath(path), bitmap, (size[0], size[1]), (pose[0], pose[1]), robot_pose,
                      laser_range if laser_range else 10.0)
