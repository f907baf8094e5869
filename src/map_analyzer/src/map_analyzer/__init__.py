"""Layout reconstruction and prediction of partially observed rooms (thesis §4.3), ROS-free."""
from .grid_map import GridMap, MapError
from .params import LayoutParams
from .pipeline import Frontier, LayoutResult, predict_layout

__all__ = ["GridMap", "MapError", "LayoutParams", "Frontier", "LayoutResult", "predict_layout"]
