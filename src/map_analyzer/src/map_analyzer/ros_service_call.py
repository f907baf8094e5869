"""One PredictLayout call as the node answers it: request message in, response message out.

`answer` is what `layout_service` runs for every request (thesis §4.3 through
`predict_layout`); the replay benchmark (`benchmark_latency --replay`) runs recorded requests
through this same function, so what it measures is the node's work minus the ROS transport.
Per-step seconds: `decode` (message -> GridMap / Frontiers), the pipeline's steps, `encode`
(rooms, gains, contour -> messages); `total` is the whole call.
"""
import time
from io import BytesIO

from . import ros_messages as rm
from .grid_map import MapError
from .pipeline import predict_layout


class Answer:
    """The response and what the node keeps of the call (for markers and recording)."""

    def __init__(self, resp, grid=None, frontiers=None, result=None, timing=None, traceback=None):
        self.resp, self.grid, self.frontiers, self.result = resp, grid, frontiers, result
        self.timing = timing or {}
        self.traceback = traceback


def answer(req, params, response_class):
    """Answer one request; never raises on input (a bad request is `error`, anything else
    `error: internal error: ...` with the traceback in `Answer.traceback`)."""
    t0 = time.perf_counter()
    timing = {}
    grid = frontiers = result = None
    try:
        grid = rm.grid_from_msg(req.map)
        frontiers = rm.frontiers_from_msgs(req.frontiers)
        t1 = time.perf_counter()
        timing["decode"] = t1 - t0
        result = predict_layout(grid, frontiers, params)
        timing.update({k: v for k, v in result.timing.items() if k != "total"})
        t2 = time.perf_counter()
        resp = response_class()
        resp.rooms = rm.rooms_msgs(grid, result)
        resp.gains = rm.gains_msgs(result)
        resp.early_stop = result.early_stop
        resp.contour = rm.polygon_msg(grid, result.contour)
        timing["encode"] = time.perf_counter() - t2
        tb = None
    except MapError as e:
        resp = response_class(error=str(e))
        result, tb = None, None
    except Exception as e:  # the node must survive any input; report instead of dying
        import traceback
        resp = response_class(error="internal error: %s: %s" % (type(e).__name__, e))
        result, tb = None, traceback.format_exc()
    timing["total"] = time.perf_counter() - t0
    resp.compute_time_s = timing["total"]
    return Answer(resp, grid, frontiers, result, timing, tb)


def request_message(grid, frontiers, request_class):
    """A PredictLayout request of (grid, frontiers) as the node receives it: serialised the way
    a client sends it and deserialised with the node's (numpy) request class."""
    from explore_msgs.msg import Frontier
    from explore_msgs.srv import PredictLayoutRequest
    from geometry_msgs.msg import Point
    req = PredictLayoutRequest()
    m = req.map
    m.header.frame_id = "map"
    m.info.resolution = grid.resolution
    m.info.height, m.info.width = grid.data.shape
    x, y, yaw = grid.origin
    m.info.origin.position.x, m.info.origin.position.y = x, y
    import math
    m.info.origin.orientation.z = math.sin(yaw / 2)
    m.info.origin.orientation.w = math.cos(yaw / 2)
    m.data = grid.data.ravel().tolist()  # int8[]: genpy packs a list of ints
    for fr in frontiers:
        pts = [Point(x=float(px), y=float(py), z=0.0) for px, py in fr.points]
        req.frontiers.append(Frontier(id=int(fr.id), cells=pts, candidate=pts[len(pts) // 2] if pts else Point()))
    buf = BytesIO()
    req.serialize(buf)
    return request_class().deserialize(buf.getvalue())
