"""Free space of a bitmap as the metrics see it: the free pixels reachable from the start pose.

``free area`` (Table 6.1 comparison) counts 4-connected free pixels reachable from the
start; ``footprint reachability`` additionally requires the robot disc to fit, as the
simulator's ground truth and the planner do.
"""
import numpy as np
from scipy import ndimage

FOUR = np.array([[0, 1, 0], [1, 1, 1], [0, 1, 0]], bool)


def reachable_mask(free: np.ndarray, start_rc) -> np.ndarray:
    """Free pixels 4-connected to ``start_rc`` (row, col); empty when the start is not free."""
    r, c = start_rc
    if not (0 <= r < free.shape[0] and 0 <= c < free.shape[1]) or not free[r, c]:
        return np.zeros_like(free, bool)
    lab, _ = ndimage.label(free, structure=FOUR)
    return lab == lab[r, c]


def free_area_m2(free: np.ndarray, start_rc, resolution: float) -> float:
    return float(reachable_mask(free, start_rc).sum()) * resolution * resolution


def footprint_reachable(free: np.ndarray, start_rc, resolution: float, robot_radius: float) -> np.ndarray:
    """Robot-centre positions reachable from the start with a disc of ``robot_radius``."""
    clearance = ndimage.distance_transform_edt(free) * resolution
    return reachable_mask(clearance > robot_radius, start_rc)


def clearance_at(free: np.ndarray, rc, resolution: float) -> float:
    """Distance [m] from pixel rc to the nearest wall pixel."""
    return float(ndimage.distance_transform_edt(free)[rc]) * resolution
