"""The part of a Stage worldfile the Python tools need: the floorplan bitmap and its placement, the
robot's start pose and the laser range, with Stage's own syntax (includes, `define` macros, nested models).

Stage scales the bitmap to the model's `size` and centres it on its `pose`; poses are [x y z yaw] with yaw
in degrees (Stage 3: [x y yaw]). A bitmap pixel is an obstacle when its first channel is at most 127 (Stage's rule, which the
simulator's C++ loader follows; alpha plays no part). Errors carry `file:line:` where the problem is.
"""
import math
import os
import re
from dataclasses import dataclass

import numpy as np

from .errors import MapFormatError
from .images import first_channel, read_image

# Words may carry indices, as Stage 4's `point[3] [x y]` and Stage 3's `block[0].point[1] [x y]`.
TOKEN = re.compile(r'"[^"\n]*"|"[^"\n]*$|[^\s\[\]()"#]+(?:\[\d+\][^\s\[\]()"#]*)+|\[|\]|\(|\)|#[^\n]*|\n|[^\s\[\]()"#]+', re.M)
MAX_INCLUDE_DEPTH = 20


class WorldFormatError(MapFormatError):
    """A Stage worldfile that cannot be read."""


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


def _read_text(path):
    try:
        with open(path, "rb") as f:
            raw = f.read()
    except OSError as error:
        raise WorldFormatError("%s: cannot read: %s" % (path, error.strerror))
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as error:
        line = raw[:error.start].count(b"\n") + 1
        raise WorldFormatError("%s:%d: bytes that are not UTF-8 text (is this a worldfile?)" % (path, line))


def _tokens(path, stack=()):
    """[(token, 'file:line')] with includes expanded in place."""
    path = os.path.abspath(path)
    if path in stack:
        raise WorldFormatError("%s: include cycle (%s)" % (path, " -> ".join(os.path.basename(p) for p in stack + (path,))))
    if len(stack) > MAX_INCLUDE_DEPTH:
        raise WorldFormatError("%s: includes nested deeper than %d" % (path, MAX_INCLUDE_DEPTH))
    text = _read_text(path)
    raw, line = [], 1
    for match in TOKEN.finditer(text):
        token = match.group(0)
        if token == "\n":
            line += 1
            continue
        if token.startswith("#"):
            continue
        if token.startswith('"') and (len(token) == 1 or not token.endswith('"')):
            raise WorldFormatError("%s:%d: unterminated string %s" % (path, line, token))
        raw.append((token, "%s:%d" % (path, line)))
    out, index = [], 0
    while index < len(raw):
        if raw[index][0] == "include" and index + 1 < len(raw) and raw[index + 1][0].startswith('"'):
            included = os.path.join(os.path.dirname(path), raw[index + 1][0].strip('"'))
            if not os.path.isfile(included):
                raise WorldFormatError("%s: include of a missing file %s" % (raw[index][1], included))
            out.extend(_tokens(included, stack + (path,)))
            index += 2
            continue
        out.append(raw[index])
        index += 1
    return out


def _value(tokens, index):
    """Parse one value (word/number/string or [list]) at tokens[index]; return (value, next index)."""
    token, where = tokens[index]
    if token == "[":
        items, index = [], index + 1
        while index < len(tokens) and tokens[index][0] != "]":
            if tokens[index][0] in ("(", ")", "["):
                raise WorldFormatError("%s: unexpected %r inside a [ list" % (tokens[index][1], tokens[index][0]))
            item, index = _value(tokens, index)
            items.append(item)
        if index >= len(tokens):
            raise WorldFormatError("%s: unterminated [ list" % where)
        return items, index + 1
    if token in ("]", ")", "("):
        raise WorldFormatError("%s: unexpected %r where a value should be" % (where, token))
    if token.startswith('"'):
        return token.strip('"'), index + 1
    return token, index + 1


def _block(tokens, index, opened_at):
    """Parse `( key value ... child ( ... ) ... )` starting after '('; return (props, children, next)."""
    props, children = {}, []
    while index < len(tokens) and tokens[index][0] != ")":
        key, where = tokens[index]
        if key in ("(", "[", "]"):
            raise WorldFormatError("%s: unexpected %r where a property name should be" % (where, key))
        if index + 1 < len(tokens) and tokens[index + 1][0] == "(":
            sub_props, sub_children, index = _block(tokens, index + 2, tokens[index + 1][1])
            children.append((key, sub_props, sub_children))
            continue
        if index + 1 >= len(tokens) or tokens[index + 1][0] == ")":
            raise WorldFormatError("%s: property %r has no value" % (where, key))
        props[key], index = _value(tokens, index + 1)
    if index >= len(tokens):
        raise WorldFormatError("%s: this ( is never closed" % opened_at)
    return props, children, index + 1


def parse(path):
    """The top-level items: (defines {name: (parent, props, children)}, instances [(type, props, children)])."""
    tokens = _tokens(path)
    defines, instances, index = {}, [], 0
    while index < len(tokens):
        word, where = tokens[index]
        if word in ("(", ")", "[", "]"):
            raise WorldFormatError("%s: unexpected %r at the top level" % (where, word))
        if word == "define":
            if index + 3 >= len(tokens) or tokens[index + 3][0] != "(":
                raise WorldFormatError("%s: malformed define (expected: define NAME PARENT ( ... ))" % where)
            name, parent = tokens[index + 1][0], tokens[index + 2][0]
            props, children, index = _block(tokens, index + 4, tokens[index + 3][1])
            defines[name] = (parent, props, children)
        elif index + 1 < len(tokens) and tokens[index + 1][0] == "(":
            props, children, index = _block(tokens, index + 2, tokens[index + 1][1])
            instances.append((word, props, children))
        else:
            if index + 1 >= len(tokens):
                raise WorldFormatError("%s: %r has no value" % (where, word))
            _, index = _value(tokens, index + 1)     # a global property (resolution, interval_sim, ...)
    return defines, instances


def _resolve(kind, props, children, defines, depth=0):
    """Base type, and props/children with the macros' defaults underneath the instance's own."""
    if depth > 50:
        raise WorldFormatError("define chain too deep (or circular) at %r" % kind)
    if kind in defines:
        parent, d_props, d_children = defines[kind]
        base, merged, merged_children = _resolve(parent, d_props, d_children, defines, depth + 1)
        merged = dict(merged)
        merged.update(props)
        return base, merged, list(merged_children) + list(children)
    return kind, dict(props), list(children)


def _floats(value, count, what):
    try:
        numbers = [float(v) for v in value] if isinstance(value, list) else None
    except (TypeError, ValueError):
        numbers = None
    if numbers is None or any(not math.isfinite(v) for v in numbers):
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
    """StageWorld of a worldfile; WorldFormatError with `file:line:` on bad input."""
    if not os.path.isfile(path):
        raise WorldFormatError("%s: no such file" % path)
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
    bitmap = os.path.join(os.path.dirname(os.path.abspath(path)), str(floorplan["bitmap"]))
    if not os.path.isfile(bitmap):
        raise WorldFormatError("%s: floorplan bitmap %s does not exist" % (path, bitmap))
    try:
        size = _floats(floorplan.get("size", []), 2, "floorplan size")
        pose = _floats(floorplan.get("pose", [0, 0, 0, 0]), 2, "floorplan pose")
    except WorldFormatError as e:
        raise WorldFormatError("%s: %s" % (path, e))
    if size[0] <= 0 or size[1] <= 0:
        raise WorldFormatError("%s: floorplan size must be positive, got %r" % (path, size[:2]))
    robot_pose = None
    if robot is not None:
        try:
            p = _floats(robot.get("pose", [0, 0, 0, 0]), 3, "robot pose")
        except WorldFormatError as e:
            raise WorldFormatError("%s: %s" % (path, e))
        # Stage 4 poses are [x y z yaw], Stage 3's [x y yaw]; yaw in degrees in both.
        robot_pose = (p[0], p[1], math.radians(p[3] if len(p) >= 4 else p[2]))
    return StageWorld(os.path.abspath(path), bitmap, (size[0], size[1]), (pose[0], pose[1]), robot_pose,
                      laser_range if laser_range else 10.0)


def obstacle_mask(bitmap_path):
    """bool (rows, cols), True where Stage sees an obstacle; row 0 at the bottom (y up)."""
    img = read_image(bitmap_path)
    return np.flipud(first_channel(img) <= 127)
