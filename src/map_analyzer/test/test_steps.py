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


def test_spatial_clustering_splits_at_the_distance_threshold():
    # Horizontal segments at y = 0, 0.2 (two faces of one wall), 0.85 (chained), 3.0 (another wall).
    segs = np.array([[0, 0, 2, 0], [0, 0.2, 2, 0.2], [3, 0.85, 5, 0.85], [0, 3.0, 4, 3.0]], float)
    labels = np.zeros(4, int)
    wall, _ = sc.spatial_clusters(segs, labels, np.array([0.0]), 0.9)
    assert wall[0] == wall[1] == wall[2] != wall[3]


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
