"""Parameters of the layout pipeline (thesis §4.3, defaults from doc/interfaces.md / thesis §6.2).

Every length is in metres and every area in square metres; the pipeline converts them to
cells with the map resolution, so the same parameters work at any resolution.
"""
from dataclasses import dataclass, fields, asdict


@dataclass
class LayoutParams:
    # Grid -> image (§4.3.1): occupancy value from which a cell is a wall.
    occupied_threshold: int = 65
    # Isolated occupied blobs smaller than this are speckle (gmapping noise), not walls [m^2].
    speckle_max_area: float = 0.03
    # Wall components no longer than this (and fully seen) are clutter, not walls: furniture,
    # columns; their segments make no wall direction and no wall [m] (0 = keep all).
    clutter_max_length: float = 1.5
    # Morphological closing radius of the wall image before Canny [m] (0 = none).
    wall_closing: float = 0.1
    # Gaussian blur of the wall image before Canny, sigma in *pixels* (0 = none): it smooths
    # the pixel staircase of walls at an angle, a raster effect, so it does not scale with the
    # resolution (in metres it would wash out thin walls on finer maps).
    canny_blur_sigma_px: float = 1.0
    # Canny hysteresis thresholds on the 8-bit wall image (grey levels).
    canny_low: float = 50.0
    canny_high: float = 150.0
    # Probabilistic Hough (§4.3.1): distance resolution [m], angle resolution [deg],
    # minimum edge support for a line [m], minimum segment length [m], largest gap bridged [m].
    hough_rho: float = 0.1
    hough_theta_deg: float = 0.5
    hough_vote_length: float = 0.8
    hough_min_line_length: float = 0.3
    hough_max_line_gap: float = 0.3
    # A segment is kept when at least this fraction of it lies within a cell of a wall cell.
    segment_min_support: float = 0.8
    # Angular clustering (§4.3.1): MeanShift bandwidth on wall directions [deg].
    meanshift_bandwidth_deg: float = 8.0
    # Wall directions (angular_clustering.select_directions): the dominant one; its
    # perpendicular when it carries this fraction of the wall length; any other one when it
    # holds a straight wall (segment) at least direction_min_wall long [m] (furniture is shorter).
    direction_min_fraction: float = 0.03
    direction_min_wall: float = 2.5
    # Spatial clustering (§4.3.1): largest distance between parallel lines of one wall [m]
    # (thesis: 0.9 m, about a doorway).
    spatial_cluster_distance: float = 0.9
    # Segments closer than this across join one wall even without overlapping along it
    # (pieces of a wall on both sides of a door); farther ones must overlap [m].
    collinear_distance: float = 0.35
    # A segment shorter than this joins at most one wall cluster and never links two (the end
    # caps of thick wall pieces on laser-traced plans chained walls metres apart) [m].
    spatial_bridge_length: float = 1.0
    # A wall (spatial cluster) whose segments cover less than this is dropped [m].
    min_wall_length: float = 0.8
    # Gaps in a wall up to this width between two free-standing jambs are doorways and count
    # as wall for room separation [m]: a 2 m opening, measured between the runs of wall cells
    # along the line (half a cell of slack at each end; Hough segments alone stop ~0.2 m short).
    door_width: float = 2.1
    # Wall cells within this distance of a representative line count as observed wall on it
    # (0 = segments only); free-standing blobs shorter than line_wall_min_run do not [m].
    line_wall_band: float = 0.1
    line_wall_min_run: float = 0.2
    # The representative line goes through the segments in the densest window of this width
    # across (one wall seen on both faces), not between walls a cluster still chains [m].
    line_offset_window: float = 0.45
    # Faces are built in the bounding box of the known cells grown by this margin [m].
    extent_margin: float = 1.0
    # A face is internal when this fraction of it lies inside the contour (§4.3.1).
    face_overlap_threshold: float = 0.5
    # DBSCAN (§4.3.1) on the wall-coverage distance between adjacent faces: faces whose
    # common edge is covered by walls for at most this fraction are in one room.
    room_dbscan_eps: float = 0.3
    # Rooms with less observed free area than this are discarded as slivers [m^2].
    min_room_area: float = 1.0
    # Algorithm 5 (§4.3.2): frontier points needed in a face to make it partial (points).
    frontier_threshold: int = 5
    # Geometric prediction (§4.3.4): adjacency steps for candidate faces, beam search bound.
    prediction_steps: int = 2
    prediction_max_candidates: int = 40
    prediction_beam_width: int = 6
    prediction_max_added_faces: int = 12
    # Weights of Phi = kU*Upsilon - kP*Psi - kO*Omega (Eq. 4.6).
    k_upsilon: float = 1.0
    k_psi: float = 1.0
    k_omega: float = 0.5
    # Early stop (§4.4): every partial room's external area below this [m^2].
    early_stop_threshold: float = 1.0

    @classmethod
    def names(cls):
        return [f.name for f in fields(cls)]

    @classmethod
    def from_dict(cls, values):
        """Build from a dict (e.g. ROS params); unknown keys are an error so typos are caught."""
        unknown = set(values) - set(cls.names())
        if unknown:
            raise ValueError("unknown layout parameter(s): %s" % ", ".join(sorted(unknown)))
        defaults = cls()
        kwargs = {}
        for f in fields(cls):
            if f.name in values:
                kwargs[f.name] = type(getattr(defaults, f.name))(values[f.name])
        return cls(**kwargs)

    def to_dict(self):
        return asdict(self)
