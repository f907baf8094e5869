"""One test group per pipeline step, on inputs with known answers."""
import math

import numpy as np
import pytest
from shapely.geometry import box

from conftest import RES
from map_analyzer import LayoutParams
from map_analyzer import angular_clustering as ac
from map_analyzer import spatial_clustering as sc
from map_analyzer.faces import build_arrangement, classify_faces
from map_analyzer.frontier_assignment import FrontierCounts
from map_analyzer.frontier_detection import detect_frontiers
from map_analyzer.grid_image import FREE, OCCUPIED, UNKNOWN, grid_to_image, remove_speckle
from map_analyzer.representative_lines import WallLine, close_doorways, representative_lines
from map_analyzer.wall_segments import detect_wall_segments


def test_grid_to_image_colours():
    img = grid_to_image(np.array([[-1, 0, 30], [64, 65, 100]], dtype=np.int8))
    assert img.tolist() == [[UNKNOWN, FREE, FREE], [FREE, OCCUPIED, OCCUPIED]]


def test_speckle_removed_walls_kept():
    img = np.full((40, 40), FREE, np.uint8)
    img[10, 10] = OCCUPIED              # speckle
    img[20, 5:35] = OCCUPIED            # wall
    out = remove_speckle(img, 3)
    assert out[10, 10] == FREE and (out[20, 5:35] == OCCUPIED).all()


def test_angular_clustering_groups_0_and_179_degrees():
    angles = np.radians([0.0, 179.0, 1.0, 178.5, 90.0, 91.0, 89.5])
    labels, centres = ac.cluster_directions(angles, 8.0)
    assert labels[0] == labels[1] == labels[2] == labels[3]
    assert labels[4] == labels[5] == labels[6] != labels[0]
    c0 = math.degrees(centres[labels[0]])
    assert min(c0, 180 - c0) < 1.0  # the wrap-around mean is ~0 deg, not ~90
    assert abs(math.degrees(centres[labels[4]]) - 90.2) < 1.0


def test_angular_clustering_at_37_degrees():
    angles = np.radians([37.0, 36.5, 37.4, 127.0, 126.6, 217.0 - 180.0])
    labels, centres = ac.cluster_directions(angles, 8.0)
    assert len(set(labels.tolist())) == 2
    assert sorted(np.round(np.degrees(centres)).tolist()) == [37.0, 127.0]


def test_minor_directions_dropped():
    labels = np.array([0, 0, 0, 1])
    out = ac.drop_minor_directions(labels, np.array([10.0, 10.0, 10.0, 0.5]), 0.03)
    assert out.tolist() == [0, 0, 0, -1]


def test_building_directions_kept_furniture_directions_dropped():
    # 0 deg: the long walls; 90 deg: short perpendicular walls (3.5 % of the length);
    # 45 deg: one 2.5 m chamfer (1.4 %); 30 deg: furniture edges, many but all under 2 m
    # (6 %); 120 deg: one 0.4 m stray segment.
    centres = np.radians([0.0, 90.0, 45.0, 30.0, 120.0])
    labels = np.array([0] * 10 + [1] * 5 + [2] + [3] * 8 + [4])
    lengths = np.array([15.0] * 10 + [1.3] * 5 + [2.5] + [1.4] * 8 + [0.4])
    out = ac.select_directions(labels, centres, lengths, 0.03, 2.0, 8.0)
    kept = sorted(set(out[out >= 0].tolist()))
    assert kept == [0, 1, 2]
    assert (out[labels == 3] == -1).all() and (out[labels == 4] == -1).all()
    # A share threshold alone keeps the furniture and drops the chamfer.
    share = ac.drop_minor_directions(labels, lengths, 0.03)
    assert sorted(set(share[share >= 0].tolist())) == [0, 1, 3]


def test_clutter_mask_furniture_not_walls():
    from map_analyzer.wall_segments import clutter_mask
    walls = np.zeros((60, 80), np.uint8)
    walls[5, 5:75] = 1                      # a 7 m wall
    walls[20:28, 20:30] = 1                 # a 1 m desk
    walls[40:44, 60:64] = 1                 # a column
    unknown = np.zeros(walls.shape, bool)
    m = clutter_mask(walls, unknown, RES, 1.5)
    assert m[20:28, 20:30].all() and m[40:44, 60:64].all() and not m[5].any()
    unknown[40:44, 64:68] = True            # seen next to unknown cells: maybe part of a wall
    assert not clutter_mask(walls, unknown, RES, 1.5)[40:44, 60:64].any()


def test_spatial_clustering_splits_at_the_distance_threshold():
    # Horizontal segments at y = 0, 0.2 (two faces of one wall), 0.85 (chained), 3.0 (another wall).
    segs = np.array([[0, 0, 2, 0], [0, 0.2, 2, 0.2], [3, 0.85, 5, 0.85], [0, 3.0, 4, 3.0]], float)
    labels = np.zeros(4, int)
    wall, _ = sc.spatial_clusters(segs, labels, np.array([0.0]), 0.9)
    assert wall[0] == wall[1] == wall[2] != wall[3]


def test_short_segments_join_a_wall_but_do_not_chain_two():
    # Two walls 2.7 m apart (both faces each), and the 0.3 m end caps of a dashed wall
    # crossing between them every 0.45 m: single linkage chains everything into one wall.
    segs = [[0, 0.0, 8, 0.0], [0, 0.3, 8, 0.3], [0, 2.7, 8, 2.7], [0, 3.0, 8, 3.0]]
    segs += [[4.0, y, 4.3, y] for y in np.arange(0.6, 2.5, 0.45)]
    segs += [[9.0, 0.1, 9.5, 0.1]]          # a short piece of the first wall, beyond its end
    segs = np.array(segs, float)
    labels = np.zeros(len(segs), int)
    thesis, _ = sc.spatial_clusters(segs, labels, np.array([0.0]), 0.9, 0.35)
    assert thesis[0] == thesis[2]
    wall, _ = sc.spatial_clusters(segs, labels, np.array([0.0]), 0.9, 0.35, bridge_length=1.0)
    assert wall[0] == wall[1] != wall[2] == wall[3]
    assert wall[-1] == wall[0]              # a short piece still joins its wall
    lines = representative_lines(segs, wall, np.zeros(wall.max() + 1, int), np.array([0.0]), 0.8)
    assert sorted(round(ln.offset, 2) for ln in lines) == [0.15, 2.85]   # the caps make no wall


def test_line_goes_through_the_wall_holding_most_length():
    # Both faces of a wall at y = 0 / 0.2 (6 m), chained to a staggered 4 m wall at y = 0.55.
    segs = np.array([[0, 0.0, 6, 0.0], [0, 0.2, 6, 0.2], [5, 0.55, 9, 0.55], [5, 0.75, 9, 0.75]], float)
    lines = representative_lines(segs, np.zeros(4, int), np.array([0]), np.array([0.0]), 0.5)
    assert abs(lines[0].offset - 0.1) < 0.03
    lines = representative_lines(segs, np.zeros(4, int), np.array([0]), np.array([0.0]), 0.5, window=0.0)
    assert lines[0].offset > 0.25           # the plain midhinge lands between the walls


def test_wall_stub_between_two_doors_read_off_the_grid():
    # Wall y = 5.0 (0.2 m thick) from x 0..3, a 0.3 m wall piece at 4..4.3, wall from 5.3: two 1 m
    # doors. Hough gives no segment on that piece, so the gap 3..5.3 looks wider than a door.
    occ = np.zeros((100, 120), bool)
    occ[49:51, 0:30] = True
    occ[49:51, 40:43] = True
    occ[49:51, 53:120] = True
    segs = np.array([[0.0, 5.0, 2.8, 5.0], [5.5, 5.0, 12.0, 5.0]])
    lab = np.zeros(2, int)
    plain = representative_lines(segs, lab, np.array([0]), np.array([0.0]), 0.8, 2.0, occ, RES)
    assert len(plain[0].intervals) == 2
    read = representative_lines(segs, lab, np.array([0]), np.array([0.0]), 0.8, 2.0, occ, RES, band=0.1)
    assert read[0].intervals.tolist() == [[pytest.approx(0.0, abs=0.05), pytest.approx(12.0, abs=0.05)]]
    # A pillar (0.8 m across) standing on the line between two walls is not wall (smaller
    # columns and furniture are clutter, taken out before: test_clutter_mask_...).
    occ2 = np.zeros((100, 120), bool)
    occ2[49:51, 0:30] = True
    occ2[46:54, 43:51] = True
    occ2[49:51, 63:120] = True
    segs2 = np.array([[0.0, 5.0, 2.8, 5.0], [6.5, 5.0, 12.0, 5.0]])
    col = representative_lines(segs2, lab, np.array([0]), np.array([0.0]), 0.8, 2.0, occ2, RES, band=0.1)
    assert len(col[0].intervals) == 2


def test_corridor_crossed_by_a_room_wall_stays_open_with_doors_near_the_junctions():
    # A partition y = 5 ends on the corridor wall x = 4; the corridor (x 4.2..6) is crossed by
    # the partition's line up to the far corridor wall x = 6. Both corridor walls have a door
    # starting 0.3 m above the line: probed at 0.4 m they look like jambs.
    occ = np.zeros((120, 100), bool)
    occ[49:51, 0:40] = True                  # partition
    occ[0:53, 40:42] = True                  # corridor wall x = 4, door from y = 5.3
    occ[63:120, 40:42] = True
    occ[0:53, 60:62] = True                  # corridor wall x = 6, door from y = 5.3
    occ[63:120, 60:62] = True
    iv = np.array([[0.0, 4.2], [5.99, 6.2]])
    assert len(close_doorways(iv, 0.0, 5.0, 2.0, occ, RES)) == 2


def test_representative_line_through_the_wall_centre_and_coverage():
    segs = np.array([[0, 0.0, 4, 0.0], [0, 0.2, 4, 0.2], [6, 0.1, 9, 0.1]], float)
    lines = representative_lines(segs, np.zeros(3, int), np.array([0]), np.array([0.0]), 0.5)
    assert len(lines) == 1
    ln = lines[0]
    assert abs(ln.offset - 0.1) < 0.06
    assert np.isclose(ln.covered_length(0, 9), 7.0)
    assert np.isclose(ln.covered_length(3, 7), 2.0)


def test_doorway_gap_closed_but_corridor_crossing_open():
    occ = np.zeros((100, 100), bool)
    occ[50, 0:40] = True
    occ[50, 50:100] = True                   # wall y=5 with a 1 m door at x 4..5
    iv = np.array([[0.0, 3.8], [5.2, 10.0]])
    closed = close_doorways(iv, 0.0, 5.05, 2.0, occ, RES)
    assert closed.tolist() == [[0.0, 10.0]]
    occ[0:50, 40] = True                      # a partition wall on one side (T-junction): still a door
    assert close_doorways(iv, 0.0, 5.05, 2.0, occ, RES).tolist() == [[0.0, 10.0]]
    occ[:, 40] = True                         # a wall crossing the line at the gap's end: open space
    assert len(close_doorways(iv, 0.0, 5.05, 2.0, occ, RES)) == 2


def test_doorway_needs_free_space_seen_beside_its_jambs():
    occ = np.zeros((100, 100), bool)
    occ[50, 0:40] = True
    occ[50, 50:100] = True
    iv = np.array([[0.0, 3.8], [5.2, 10.0]])
    occ[0:50, 40] = True                     # a partition on one side of the jamb (T-junction)
    unknown = np.zeros(occ.shape, bool)
    assert len(close_doorways(iv, 0.0, 5.05, 2.0, occ, RES, blocked=occ | unknown)) == 1
    unknown[53:70, 30:48] = True             # the other side not seen (a partial map)
    assert len(close_doorways(iv, 0.0, 5.05, 2.0, occ, RES, blocked=occ | unknown)) == 2


def test_own_wall_extent_with_the_line_on_the_centre_or_on_a_face():
    from map_analyzer.representative_lines import wall_extent
    occ = np.zeros((100, 100), bool)
    occ[48:52, :] = True                     # a 0.4 m wall, y 4.8..5.2
    iv = np.array([[1.0, 9.0]])
    lo, hi = wall_extent(iv, 0.0, 5.0, occ, RES)
    assert abs(lo - 0.2) <= 0.05 and abs(hi - 0.2) <= 0.05
    lo, hi = wall_extent(iv, 0.0, 5.2, occ, RES)     # along its top face
    assert abs(lo - 0.4) <= 0.05 and hi <= 0.05


def test_hough_finds_the_four_walls_of_a_rotated_room():
    from map_analyzer import synthetic_maps as sm
    plan = sm.FloorPlan([box(0, 0, 6, 4)], [], 0.2)
    data, _, _ = sm.render(plan, RES, 37.0)
    segs = detect_wall_segments(grid_to_image(data), RES, LayoutParams())
    ang = np.degrees(ac.segment_directions(segs))
    d = np.minimum(np.abs(((ang - 37.0) + 90) % 180 - 90), np.abs(((ang - 127.0) + 90) % 180 - 90))
    length = np.hypot(*(segs[:, 2:] - segs[:, :2]).T)
    assert length.sum() > 2 * (6 + 4)         # both faces of most of the walls
    assert np.average(d, weights=length) < 1.5


def _square_lines():
    # Lines x = 2 and y = 2 in a 4 x 4 extent: four 2 x 2 faces.
    return [WallLine(math.pi / 2, -2.0, np.array([[0.0, 4.0]]), 4.0), WallLine(0.0, 2.0, np.zeros((0, 2)), 0.0)]


def test_faces_of_two_crossing_lines_and_their_edges():
    arr = build_arrangement(_square_lines(), (0, 0, 4, 4), (40, 40), RES)
    assert arr.n_faces == 4
    assert np.allclose(sorted(arr.areas), [4, 4, 4, 4])
    inner = (arr.edge_faces >= 0).all(axis=1)
    assert inner.sum() == 4                   # four interior half-lines
    cov = arr.coverage()[inner]
    on_x2 = arr.edge_line[inner] == 0
    assert np.allclose(cov[on_x2], 1.0) and np.allclose(cov[~on_x2], 0.0)
    # Raster: every cell belongs to the face containing it.
    assert (arr.labels >= 0).all()
    assert len(np.unique(arr.labels)) == 4


def test_face_classification_by_contour_overlap():
    arr = build_arrangement(_square_lines(), (0, 0, 4, 4), (40, 40), RES)
    mask = np.zeros((40, 40), np.uint8)
    mask[:, :20] = 1                          # left half explored
    mask[20:28, 20:] = 1                      # 40 % of the top-right face
    internal, frac = classify_faces(arr, mask, 0.5, RES)
    assert internal.sum() == 2
    assert np.isclose(sorted(frac)[1], 0.4, atol=0.01)


def test_algorithm5_picks_the_frontier_with_most_points_above_threshold():
    arr = build_arrangement(_square_lines(), (0, 0, 4, 4), (40, 40), RES)
    f0 = arr.labels[5, 5]
    cells = [(np.full(7, 5), np.arange(5, 12)), (np.full(9, 6), np.arange(5, 14)), (np.full(3, 30), np.arange(30, 33))]
    counts = FrontierCounts(arr, cells)
    front, cnt = counts.assign(5)
    assert front[f0] == 1 and cnt[f0] == 9
    assert front[arr.labels[30, 30]] == -1    # 3 points are below the threshold


def test_frontier_detection_groups_diagonal_staircases():
    data = np.full((30, 30), -1, np.int8)
    for i in range(30):
        data[i, :i] = 0                       # a 45 deg free/unknown border
    fr = detect_frontiers(data == 0, data < 0)
    assert len(fr) == 1 and fr[0][0].size >= 28


def test_params_reject_unknown_names():
    with pytest.raises(ValueError):
        LayoutParams.from_dict({"no_such_param": 1})
    assert LayoutParams.from_dict({"spatial_cluster_distance": "1.2"}).spatial_cluster_distance == 1.2
