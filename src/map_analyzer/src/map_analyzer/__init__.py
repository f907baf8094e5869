"""Layout reconstruction and prediction of partially observed rooms (thesis §4.3), ROS-free.

The names below are imported on first use (PEP 562): `map_analyzer.params` alone does not pull
in OpenCV, scikit-learn and shapely (seconds of imports), so the node can advertise its service
before the pipeline is loaded (layout_service, PipelineLoader)."""
import importlib

_NAMES = {"GridMap": "grid_map", "MapError": "grid_map", "LayoutParams": "params", "Frontier": "pipeline",
          "LayoutResult": "pipeline", "predict_layout": "pipeline"}

__all__ = list(_NAMES)


def __getattr__(name):
    if name in _NAMES:
        return getattr(importlib.import_module("." + _NAMES[name], __name__), name)
    raise AttributeError("module %r has no attribute %r" % (__name__, name))
