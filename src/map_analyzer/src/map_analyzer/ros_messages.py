"""Translation between ROS messages and the ROS-free pipeline (used only by the node).

This is the one module of the package that imports ROS message types; the pipeline modules
never do, so they can be tested and used offline without ROS.
"""
import math

import numpy as np
import shapely
from explore_msgs.msg import FrontierGain, Room
from geometry_msgs.msg import Point, Point32, Polygon
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from .grid_map import GridMap, MapError
from .overlay import room_colour
from .pipeline import Frontier, main_ring


def grid_from_msg(msg):
    info = msg.info
    q = info.origin.orientation
    vals = [info.resolution, info.origin.position.x, info.origin.position.y, q.x, q.y, q.z, q.w]
    if not all(math.isfinite(v) for v in vals):
        raise MapError("map info has a non-finite resolution or origin")
    norm = math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w)
    if norm < 1e-9:
        yaw = 0.0  # an all-zero quaternion is what an unset Pose has: treat as identity
    else:
        yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
    return GridMap.from_msg_fields(info.width, info.height, info.resolution, msg.data,
                                   (info.origin.position.x, info.origin.position.y, yaw))


def frontiers_from_msgs(msgs):
    return [Frontier(int(f.id), np.array([[p.x, p.y] for p in f.cells], dtype=float).reshape(-1, 2)) for f in msgs]


def polygon_msg(grid, poly):
    ring = main_ring(poly)
    out = Polygon()
    if len(ring):
        out.points = [Point32(x=float(x), y=float(y), z=0.0) for x, y in grid.to_map(ring)]
    return out


def rooms_msgs(grid, result):
    out = []
    for k, r in enumerate(result.rooms):
        m = Room()
        m.id = k
        m.polygon = polygon_msg(grid, r.polygon)
        m.observed_polygon = polygon_msg(grid, r.observed_polygon)
        m.partial = bool(r.partial)
        m.predicted = bool(r.predicted)
        m.frontier_id = int(result.frontier_ids[r.frontier]) if r.frontier >= 0 else -1
        m.real_area = float(r.real_area)
        m.external_area = float(r.external_area)
        out.append(m)
    return out


def gains_msgs(result):
    return [FrontierGain(frontier_id=int(fid), gain=float(g), distance=-1.0, utility=0.0, evaluated=True)
            for fid, g in sorted(result.gains.items())]


def _rgba(bgr, a):
    b, g, r = bgr
    return ColorRGBA(r=r / 255.0, g=g / 255.0, b=b / 255.0, a=a)


def _triangles(grid, geom, z):
    pts = []
    if geom is None or geom.is_empty:
        return pts
    for tri in shapely.get_parts(shapely.constrained_delaunay_triangles(geom)):
        for x, y in grid.to_map(np.asarray(tri.exterior.coords)[:3]):
            pts.append(Point(x=float(x), y=float(y), z=z))
    return pts


def markers(grid, result, header):
    """Rooms filled in their colours, predicted extensions lighter and raised, partial rooms
    outlined in thick orange, room labels, and the contour in blue."""
    arr = MarkerArray()
    clear = Marker(action=Marker.DELETEALL)
    clear.header = header
    arr.markers.append(clear)
    mid = 0

    def new(ns, typ):
        nonlocal mid
        m = Marker()
        m.header = header
        m.ns = ns
        m.id = mid
        mid += 1
        m.type = typ
        m.action = Marker.ADD
        m.pose.orientation.w = 1.0
        m.scale.x = m.scale.y = m.scale.z = 1.0
        return m

    for k, r in enumerate(result.rooms):
        col = room_colour(k)
        obs = r.observed_polygon if r.observed_polygon is not None else r.polygon
        m = new("rooms", Marker.TRIANGLE_LIST)
        m.color = _rgba(col, 0.5)
        m.points = _triangles(grid, obs, 0.0)
        if m.points:
            arr.markers.append(m)
        if r.predicted:
            ext = shapely.difference(r.polygon, obs)
            m = new("predicted_extension", Marker.TRIANGLE_LIST)
            m.color = _rgba(col, 0.25)
            m.points = _triangles(grid, ext, 0.02)
            if m.points:
                arr.markers.append(m)
        ring = main_ring(r.polygon)
        if len(ring):
            m = new("partial_rooms" if r.partial else "room_outlines", Marker.LINE_STRIP)
            m.scale.x = 0.15 if r.partial else 0.05
            m.color = ColorRGBA(r=1.0, g=0.55, b=0.0, a=1.0) if r.partial else ColorRGBA(r=0.2, g=0.2, b=0.2, a=1.0)
            pts = grid.to_map(ring)
            m.points = [Point(x=float(x), y=float(y), z=0.05) for x, y in np.vstack([pts, pts[:1]])]
            arr.markers.append(m)
            c = r.polygon.representative_point()
            t = new("room_labels", Marker.TEXT_VIEW_FACING)
            (x, y), = grid.to_map([[c.x, c.y]])
            t.pose.position = Point(x=float(x), y=float(y), z=0.3)
            t.scale.z = 0.5
            t.color = ColorRGBA(r=0.0, g=0.0, b=0.0, a=1.0)
            t.text = "%d%s %.1f m2" % (k, "P" if r.partial else "", r.real_area if r.partial else r.polygon.area)
            arr.markers.append(t)
    ring = main_ring(result.contour)
    if len(ring):
        m = new("contour", Marker.LINE_STRIP)
        m.scale.x = 0.05
        m.color = ColorRGBA(r=0.0, g=0.4, b=1.0, a=1.0)
        pts = grid.to_map(ring)
        m.points = [Point(x=float(x), y=float(y), z=0.04) for x, y in np.vstack([pts, pts[:1]])]
        arr.markers.append(m)
    return arr
