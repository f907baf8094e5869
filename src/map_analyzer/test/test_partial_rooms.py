"""§4.3.2-4.3.5 on synthetic maps with known answers."""
import numpy as np
from shapely.geometry import box

from conftest import RES, frontier_near, frontiers_of, grid, unknown_box
from map_analyzer import Frontier, LayoutParams, predict_layout
from map_analyzer import synthetic_maps as sm


def _room_containing(result, xy):
    from shapely.geometry import Point
    hits = [r for r in result.rooms if r.polygon.contains(Point(*xy))]
    assert len(hits) == 1, "expected exactly one room at %s, got %d" % (xy, len(hits))
    return hits[0]


def test_room_with_unseen_doorway_is_partial_and_tied_to_its_frontier():
    # Rooms A | B | C in a row, doors A-B and B-C; B (and both doorways) never seen.
    plan = sm.FloorPlan([box(0, 0, 6, 5), box(6, 0, 12, 5), box(12, 0, 18, 5)],
                        [box(5.9, 2.0, 6.1, 2.9), box(11.9, 1.0, 12.1, 1.9)], 0.2)
    data, lab, rooms = sm.render(plan, RES, 0.0, margin=1.0)
    bx0, by0, bx1, by1 = rooms[1].bounds
    seen = data.copy()
    seen[lab == 2] = -1  # B's inside
    door_cells = (data == 0) & (lab == 0)  # free cells of the two doorways
    seen[door_cells] = -1
    fr = frontiers_of(seen, ids=[40 + k for k in range(100)])
    fa = frontier_near(fr, (bx0 - 0.2, by0 + 2.45))
    fc = frontier_near(fr, (bx1 + 0.2, by0 + 1.45))
    assert fa.id != fc.id
    res = predict_layout(grid(seen), fr)
    a = _room_containing(res, rooms[0].centroid.coords[0])
    c = _room_containing(res, rooms[2].centroid.coords[0])
    assert a.partial and c.partial
    assert res.frontier_ids[a.frontier] == fa.id
    assert res.frontier_ids[c.frontier] == fc.id
    # The unseen room B lies behind observed walls (apart from the doors): no prediction into it.
    assert a.polygon.area < 6 * 5 + 3


def test_frontier_below_threshold_leaves_room_fully_observed(two_rooms):
    data, _, _ = two_rooms
    # A 4-cell frontier (below the threshold of 5 points) inside the first room.
    pts = np.array([[2.05 + 0.1 * k, 3.05] for k in range(4)])
    res = predict_layout(grid(data), [Frontier(9, pts)])
    assert not any(r.partial for r in res.rooms)
    res = predict_layout(grid(data), [Frontier(9, pts)], LayoutParams(frontier_threshold=4))
    assert sum(r.partial for r in res.rooms) == 1


def _corner_plan():
    # Room R [0,8]x[0,6]; neighbours whose walls continue through R as lines y=3 and x=3.
    rooms = [box(0, 0, 8, 6), box(8, 0, 12, 3), box(8, 3, 12, 6), box(0, -4, 3, 0), box(3, -4, 8, 0)]
    doors = [box(7.9, 1.0, 8.1, 1.9), box(7.9, 4.0, 8.1, 4.9), box(1.0, -0.1, 1.9, 0.1), box(5.0, -0.1, 5.9, 0.1)]
    return sm.FloorPlan(rooms, doors, 0.2)


def test_room_seen_except_one_corner_is_predicted_to_its_rectangle():
    data, _, rooms = sm.render(_corner_plan(), RES, 0.0, margin=1.0)
    ox, oy = rooms[0].bounds[0], rooms[0].bounds[1]  # R's corner in the grid frame
    # The top-left corner of R, with its walls, is unknown, a little beyond the lines x=3, y=3
    # that cut R into faces, so the frontier lies in R's observed faces.
    seen = unknown_box(data, 0.0, oy + 2.9, ox + 3.1, data.shape[0] * RES)
    res = predict_layout(grid(seen), frontiers_of(seen))
    r = _room_containing(res, (ox + 6.0, oy + 1.5))
    assert r.partial and r.predicted
    truth = rooms[0]
    iou = r.polygon.intersection(truth).area / r.polygon.union(truth).area
    obs_iou = r.observed_polygon.intersection(truth).area / r.observed_polygon.union(truth).area
    assert iou > 0.95, iou
    assert iou > obs_iou


def test_enclosed_unknown_pocket_has_zero_external_area(two_rooms):
    data, _, rooms = two_rooms
    ox, oy = rooms[0].bounds[:2]
    pocket = unknown_box(data, ox + 2.0, oy + 2.0, ox + 3.0, oy + 3.0)  # 1 m^2 inside room 1
    res = predict_layout(grid(pocket), frontiers_of(pocket))
    r = _room_containing(res, (ox + 1.0, oy + 1.0))
    assert r.partial  # the pocket's rim is a frontier of 40 points
    assert r.external_area == 0.0
    assert abs(r.real_area - 1.0) < 0.05
    assert res.early_stop  # every partial room's external area is below 1 m^2


def test_open_room_has_external_area_and_blocks_early_stop(two_rooms):
    data, _, rooms = two_rooms
    ox, oy = rooms[1].bounds[:2]
    half = unknown_box(data, ox + 2.5, 0.0, data.shape[1] * RES, data.shape[0] * RES)
    fr = frontiers_of(half)
    res = predict_layout(grid(half), fr)
    partial = [r for r in res.rooms if r.partial]
    assert partial and max(r.external_area for r in partial) > 1.0
    assert not res.early_stop
    # Gains are reported per tied frontier and equal the tied rooms' unknown area.
    for fid, g in res.gains.items():
        tied = [r for r in partial if res.frontier_ids[r.frontier] == fid]
        assert np.isclose(g, sum(r.real_area for r in tied))


def test_frontier_face_next_to_observed_room_joins_it():
    data, _, rooms = sm.render(_corner_plan(), RES, 0.0, margin=1.0)
    ox, oy = rooms[0].bounds[0], rooms[0].bounds[1]
    # Unknown area strictly inside R's corner face: its frontier is in an external face.
    seen = unknown_box(data, 0.0, oy + 3.4, ox + 2.6, data.shape[0] * RES)
    res = predict_layout(grid(seen), frontiers_of(seen))
    r = _room_containing(res, (ox + 6.0, oy + 1.5))
    assert r.partial and r.frontier >= 0
    truth = rooms[0]
    assert r.polygon.intersection(truth).area / r.polygon.union(truth).area > 0.95


class _PointCounts:
    """Frontier points per (face, frontier), as frontier_assignment's counts hold them."""

    def __init__(self, points, n_frontiers):
        self.points, self.n = points, n_frontiers

    def totals_in(self, faces):
        out = np.zeros(self.n)
        for (face, frontier), count in self.points.items():
            if face in faces:
                out[frontier] += count
        return out


def test_a_room_with_two_frontiers_is_tied_to_the_one_with_most_points_inside_it():
    # §4.3.2: one frontier per partial room, the one with most points in the room's partial faces.
    # Faces 1 and 2 belong to the room; frontier 0 has 3 points in face 1, frontier 2 has 2 + 2 in
    # faces 1 and 2 (more in all, fewer in any one face); face 3, outside the room, does not count.
    from map_analyzer.partial_rooms import identify_partial_rooms
    from map_analyzer.room import Room
    face_front = np.array([-1, 0, 2, 1])
    counts = _PointCounts({(1, 0): 3, (1, 2): 2, (2, 2): 2, (3, 1): 50}, 3)
    room, closed = Room(faces={1, 2}), Room(faces={0})
    identify_partial_rooms([room, closed], face_front, counts)
    assert room.partial and room.frontier == 2
    assert not closed.partial and closed.frontier == -1
    counts.points[(1, 0)] = 5
    identify_partial_rooms([room], face_front, counts)
    assert room.frontier == 0
