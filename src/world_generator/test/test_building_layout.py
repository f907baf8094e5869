import math

import pytest
from shapely.ops import unary_union

from world_generator.building_layout import BuildingParams, generate_plan
from world_generator.door_placement import DOOR_MAX, DOOR_MIN
from world_generator.floor_plan import CORRIDOR, HALL


def wkts(plan):
    return [r.polygon.wkt for r in plan.regions]


def door_graph_reaches_everything(plan):
    reached = {r.id for r in plan.regions if r.kind == CORRIDOR}
    grew = True
    while grew:
        grew = False
        for d in plan.doors:
            a, b = d.between
            if (a in reached) != (b in reached):
                reached |= {a, b}
                grew = True
    return reached == {r.id for r in plan.regions}


def test_same_seed_same_plan_other_seed_other_plan():
    p = BuildingParams("medium", "T", 60.0, rows=(2, 1))
    a, b, c = generate_plan(p, 5), generate_plan(p, 5), generate_plan(p, 6)
    assert wkts(a) == wkts(b)
    assert [d.center for d in a.doors] == [d.center for d in b.doors]
    assert wkts(a) != wkts(c)


@pytest.mark.parametrize("shape", ["straight", "L", "T", "loop"])
@pytest.mark.parametrize("complexity", ["low", "medium", "high"])
def test_plans_are_tilings_with_connected_doors(shape, complexity):
    rows = (1, 1) if complexity == "low" else (2, 1)
    p = BuildingParams(complexity, shape, 70.0, rows=rows, halls=2 if complexity == "high" else 0,
                       nonconvex=2 if complexity == "high" else 0)
    plan = generate_plan(p, 3)
    areas = sum(r.polygon.area for r in plan.regions)
    assert unary_union([r.polygon for r in plan.regions]).area == pytest.approx(areas, rel=1e-4)
    assert door_graph_reaches_everything(plan)
    for d in plan.doors:
        assert DOOR_MIN - 1e-9 <= d.width <= DOOR_MAX + 1e-9
    for w in plan.walls:
        assert 0.1 - 1e-9 <= w.thickness <= 0.3 + 1e-9


def test_medium_has_rooms_behind_rooms():
    plan = generate_plan(BuildingParams("medium", "straight", 60.0, rows=(2, 2)), 4)
    corridors = [r for r in plan.regions if r.kind == CORRIDOR]
    behind = [r for r in plan.regions if r.kind != CORRIDOR and
              all(r.polygon.distance(c.polygon) > 1.0 for c in corridors)]
    assert len(behind) >= 5
    # ...and they are entered through other rooms.
    corridor_ids = {c.id for c in corridors}
    for r in behind:
        assert any(r.id in d.between and not (set(d.between) & corridor_ids) for d in plan.doors)


def test_high_has_halls_and_nonconvex_rooms():
    plan = generate_plan(BuildingParams("high", "loop", 150.0, rows=(1, 2), center="hall", halls=3,
                                        nonconvex=3), 7)
    assert plan.count(HALL) >= 3
    nonconvex = [r for r in plan.regions if r.polygon.convex_hull.area - r.polygon.area > 2.0]
    assert len(nonconvex) >= 3


def _oblique_walls(plan):
    def axis_aligned(w):
        (x0, y0), (x1, y1) = w.segment.coords
        return abs(x0 - x1) < 1e-6 or abs(y0 - y1) < 1e-6
    return [w for w in plan.walls if not axis_aligned(w)]


def test_axis_aligned_by_default_and_options_for_oblique_and_rotation():
    base = BuildingParams("high", "straight", 60.0, rows=(2, 1), halls=1)
    assert not _oblique_walls(generate_plan(base, 8))
    oblique = generate_plan(BuildingParams("high", "straight", 60.0, rows=(2, 1), oblique_prob=0.5, chamfers=2), 8)
    assert len(_oblique_walls(oblique)) >= 3
    plain = generate_plan(base, 8)
    rotated = generate_plan(BuildingParams("high", "straight", 60.0, rows=(2, 1), halls=1, rotation_deg=30.0), 8)
    assert len(_oblique_walls(rotated)) == len(rotated.walls)
    assert sum(r.polygon.area for r in rotated.regions) == pytest.approx(
        sum(r.polygon.area for r in plain.regions), rel=1e-6)
    assert rotated.start_pose[2] == pytest.approx(math.radians(30.0))


def test_bad_parameters_are_rejected():
    with pytest.raises(ValueError):
        generate_plan(BuildingParams("weird"), 1)
    with pytest.raises(ValueError):
        generate_plan(BuildingParams("low", "zigzag"), 1)
