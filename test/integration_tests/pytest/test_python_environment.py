"""The Python environment the nodes run in: Debian's NumPy under the venv, the PyPI extras, the messages."""
import io
import sys

import numpy


def test_numpy_is_debians():
    # pip must never replace Debian's NumPy: cv2, sklearn and scipy are built against it.
    assert numpy.__file__.startswith("/usr/lib/python3/dist-packages"), numpy.__file__
    import cv2  # noqa: F401  (fails with _ARRAY_API errors when NumPy was replaced)
    import sklearn.cluster
    labels = sklearn.cluster.DBSCAN(eps=0.5, min_samples=1).fit_predict([[0.0], [0.1], [5.0]])
    assert len(set(labels)) == 2


def test_pypi_extras():
    import fcl
    import shapely
    from shapely.geometry import box
    assert shapely.__version__.startswith("2.")
    assert box(0, 0, 2, 1).area == 2.0
    a = fcl.CollisionObject(fcl.Sphere(0.2), fcl.Transform(numpy.array([0.0, 0.0, 0.0])))
    b = fcl.CollisionObject(fcl.Box(1.0, 1.0, 1.0), fcl.Transform(numpy.array([0.6, 0.0, 0.0])))
    assert fcl.collide(a, b, fcl.CollisionRequest(), fcl.CollisionResult()) == 1


def test_interpreter_is_debians_in_the_venv():
    assert ".venv" in sys.prefix
    assert sys.base_prefix == "/usr"


def test_explore_msgs_roundtrip():
    from geometry_msgs.msg import Point32
    from explore_msgs.msg import Room
    room = Room(id=3, partial=True, frontier_id=7, real_area=4.5, external_area=0.5)
    room.polygon.points = [Point32(0, 0, 0), Point32(2, 0, 0), Point32(2, 2, 0)]
    buf = io.BytesIO()
    room.serialize(buf)
    back = Room()
    back.deserialize(buf.getvalue())
    assert back.frontier_id == 7 and back.partial and len(back.polygon.points) == 3
