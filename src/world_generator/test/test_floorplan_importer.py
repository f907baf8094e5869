"""import_floorplan on small hand-made plans of each kind the real maps come in (drawn with a grey
outside and anti-aliased, light-grey-filled walls; a scan with the unknown grey 205 outside; a plan
on white; an alpha channel) and on bad input (doc/interfaces.md)."""
import csv
import json
import os

import cv2
import numpy as np
import pytest
from scipy import ndimage

from world_generator import world_bundle
from world_generator.floorplan_cli import main
from world_generator.floorplan_importer import (FloorplanError, MIN_ROOM_M2, free_pixels, import_floorplan,
                                                read_gray)

RES = 0.1
H, W = 60, 80


def truth():
    """The plan's geometry on a 60 x 80 px grid (0.1 m/px): wall, building free space, GT lines.

    Two rooms joined by a 1 m door in a 0.2 m inner wall; the left one holds a sealed 4 x 4 px
    pocket (free, but not the building), the right one a nook the GT cuts off (0.72 m², dropped).
    """
    wall = np.zeros((H, W), bool)
    wall[8:52, 8:72] = True
    wall[10:50, 10:70] = False
    wall[10:50, 33:35] = True
    wall[25:35, 33:35] = False          # door
    wall[40:48, 12:20] = True           # the pocket's walls ...
    pocket = np.zeros((H, W), bool)
    pocket[42:46, 14:18] = True
    wall[pocket] = False                # ... and its inside
    inside = np.zeros((H, W), bool)
    inside[10:50, 10:70] = True
    inside &= ~wall & ~pocket
    lines = np.zeros((H, W), bool)
    lines[25:35, 33:35] = True          # across the door
    lines[18, 60:70] = True             # the nook's sides
    lines[10:19, 60] = True
    return wall, inside, pocket, lines


def right_room(lines, inside):
    m = np.zeros((H, W), bool)
    m[10:50, 35:70] = True
    m[10:18, 61:70] = False             # the nook
    return m & inside & ~lines


def draw(kind):
    """(plan, gt) images of the truth in the given kind."""
    wall, inside, pocket, lines = truth()
    free = inside | pocket
    if kind == "drawn":
        img = np.full((H, W), 178, np.uint8)            # IPA's grey outside
        img[free] = 255
        img[wall] = 211                                 # light-grey wall fill ...
        outline = wall & ~ndimage.binary_erosion(wall, np.ones((3, 3), bool))
        img[outline & (ndimage.binary_dilation(~wall) & ~free)] = 0    # ... black outline outside
        gt = img.copy()
        gt[lines] = 0
        # Anti-aliasing: a light blur of both, as a drawing program's export would have.
        return cv2.GaussianBlur(img, (3, 3), 0.7), cv2.GaussianBlur(gt, (3, 3), 0.7)
    if kind == "scan":
        img = np.full((H, W), 205, np.uint8)            # ROS unknown outside
        img[free] = 254
        img[wall] = 0
        img[3, 3] = img[0, 40] = img[55, 75] = 254      # speckle in the unknown, one on the border
        gt = img.copy()
        gt[lines] = 0
        return img, gt
    if kind == "white":
        img = np.full((H, W), 255, np.uint8)
        img[wall] = 0
        gt = img.copy()
        gt[lines] = 0
        return img, gt
    if kind == "alpha":
        img, gt = draw("scan")
        rgba = cv2.cvtColor(img, cv2.COLOR_GRAY2BGRA)
        outside = ~(wall | free)
        rgba[outside] = (255, 255, 255, 0)              # transparent white: outside, not free
        rgba[40:45, 40:50] = (255, 255, 255, 0)         # a transparent patch in the right room
        return rgba, gt
    raise ValueError(kind)


def expected_free(kind):
    _, inside, _, _ = truth()
    out = inside.copy()
    if kind == "alpha":
        out[40:45, 40:50] = False
    return out


def write_plan(tmp_path, kind, name=None):
    name = name or kind
    img, gt = draw(kind)
    cv2.imwrite(str(tmp_path / (name + ".png")), img)
    cv2.imwrite(str(tmp_path / (name + "_gt_segmentation.png")), gt)
    return str(tmp_path / (name + ".png")), str(tmp_path / (name + "_gt_segmentation.png"))


def on_source_grid(world, mask):
    """A mask of the (cropped) world back on the source image's grid (origin = its bottom-left)."""
    c0 = int(round(world.origin[0] / world.resolution))
    h = world.bitmap.shape[0]
    r0 = H - h - int(round(world.origin[1] / world.resolution))
    out = np.zeros((H, W), mask.dtype)
    out[r0:r0 + h, c0:c0 + world.bitmap.shape[1]] = mask
    return out


def deepest(mask):
    """Brute force: the pixels of `mask` farthest from every pixel outside it (for the start rule)."""
    inside, outside = np.argwhere(mask), np.argwhere(~mask)
    d = np.array([np.sqrt(((outside - p) ** 2).sum(axis=1)).min() for p in inside])
    return {tuple(p) for p in inside[d >= d.max() - 1e-9]}


def test_grey_levels_of_the_real_maps_are_classified_as_documented():
    # outside 178 / 180 (drawn), 205 (scan), wall fill 204 / 211, anti-aliased 249: solid; 250+ free.
    gray = np.array([[0, 170, 178, 180, 204, 205, 211, 249, 250, 254, 255]], np.uint8)
    assert free_pixels(gray).tolist() == [[False] * 8 + [True] * 3]


def test_alpha_is_composited_over_the_unknown_grey(tmp_path):
    rgba = np.zeros((1, 4, 4), np.uint8)
    rgba[0, :, :3] = 255
    rgba[0, :, 3] = [0, 128, 250, 255]
    cv2.imwrite(str(tmp_path / "a.png"), rgba)
    assert read_gray(str(tmp_path / "a.png"), "map").tolist() == [[205, 230, 254, 255]]


@pytest.mark.parametrize("kind", ["drawn", "scan", "white", "alpha"])
def test_classification_and_solid_outside(tmp_path, kind):
    world, notes = import_floorplan(*write_plan(tmp_path, kind), RES)
    got, want = on_source_grid(world, world.free), expected_free(kind)
    if kind == "drawn":
        # Anti-aliasing eats at most the one pixel next to a wall, never adds free space.
        assert not (got & ~want).any()
        assert not (ndimage.binary_erosion(want, np.ones((3, 3), bool)) & ~got).any()
    else:
        assert (got == want).all()
    # Everything outside the building, the sealed pocket and the speckle included, is solid.
    assert not got[~want].any()
    wall = world.bitmap == 0
    assert wall[0].all() and wall[-1].all() and wall[:, 0].all() and wall[:, -1].all()
    assert world.free_area_m2() == pytest.approx(got.sum() * RES ** 2)
    assert world.meta["outside_free_px"] > 0
    if kind == "white":
        assert any("touching the image border" in n for n in notes)


@pytest.mark.parametrize("kind", ["drawn", "scan", "white", "alpha"])
def test_gt_rooms_flood_fill_and_1m2_filter(tmp_path, kind):
    world, _ = import_floorplan(*write_plan(tmp_path, kind), RES)
    _, inside, _, lines = truth()
    labels = on_source_grid(world, world.labels)
    assert [r["id"] for r in world.rooms] == [1, 2] and {r["kind"] for r in world.rooms} == {"room"}
    # Left room first (raster order of the segments' first pixels), then the right one.
    assert labels[30, 20] == 1 and labels[30, 50] == 2
    assert labels[12, 65] == 0                                  # the nook: 0.72 m² < 1 m²
    assert not (world.labels[~world.free]).any()                # labels only on free pixels
    # Dropped: the nook, the pocket (outside the building), plus the white outside on white and
    # the three speckles of the scan (white in its GT too).
    assert world.meta["gt_segments_dropped"] == {"drawn": 2, "white": 3, "scan": 5, "alpha": 5}[kind]
    for r in world.rooms:
        assert r["area_m2"] >= MIN_ROOM_M2
        assert r["area_m2"] == pytest.approx((world.labels == r["id"]).sum() * RES ** 2)
    if kind in ("scan", "white"):
        assert (labels == 2).sum() == right_room(lines, inside).sum()


@pytest.mark.parametrize("kind", ["drawn", "scan", "white", "alpha"])
def test_start_pose_is_deepest_in_the_largest_gt_room(tmp_path, kind):
    world, _ = import_floorplan(*write_plan(tmp_path, kind), RES)
    r, c = world.start_pixel()
    sizes = {room["id"]: room["area_m2"] for room in world.rooms}
    largest = max(sizes, key=lambda k: (sizes[k], -k))
    assert world.labels[r, c] == largest == world.meta["start_room"] == 2
    assert (r, c) in deepest(world.labels == largest)
    clearance = ndimage.distance_transform_edt(world.free)[r, c] * RES
    assert clearance > 0.2 and world.meta["start_clearance_m"] == pytest.approx(clearance, abs=1e-3)
    assert world.start_pose[2] == 0.0
    again, _ = import_floorplan(*write_plan(tmp_path, kind), RES)
    assert again.start_pose == world.start_pose


def test_start_skips_a_room_the_robot_does_not_fit(tmp_path):
    img = np.full((40, 120), 205, np.uint8)
    img[5:8, 5:100] = 254            # 0.3 m wide corridor, 2.8 m²: the largest room, too narrow
    img[3:19, 100:115] = 254         # 1.5 m x 1.6 m room at its end
    gt = img.copy()
    gt[5:8, 99] = 0                  # the GT's door line (no wall: the corridor's end stays narrow)
    cv2.imwrite(str(tmp_path / "n.png"), img)
    cv2.imwrite(str(tmp_path / "n_gt.png"), gt)
    world, _ = import_floorplan(str(tmp_path / "n.png"), str(tmp_path / "n_gt.png"), RES)
    corridor = max(world.rooms, key=lambda r: r["area_m2"])
    r, c = world.start_pixel()
    assert world.labels[r, c] not in (0, corridor["id"])
    img[3:19, 100:115] = 205
    cv2.imwrite(str(tmp_path / "n.png"), img)
    with pytest.raises(FloorplanError, match="the robot fits nowhere"):
        import_floorplan(str(tmp_path / "n.png"), str(tmp_path / "n_gt.png"), RES)


@pytest.mark.parametrize("kind", ["drawn", "scan", "white", "alpha"])
def test_written_world_loads_with_the_project_readers(tmp_path, kind):
    """The .world and .yaml through the readers the tools use (map_formats, via grid_tours' ground truth
    and map_analyzer): the same free mask."""
    ground_truth_grid = pytest.importorskip("grid_tours.ground_truth_grid")
    stage_world = pytest.importorskip("map_formats.stage_world")
    map_io = pytest.importorskip("map_analyzer.map_io")
    plan, gt = write_plan(tmp_path, kind)
    out = tmp_path / "out"
    assert main([plan, "--gt", gt, "--resolution", str(RES), "--out", str(out)]) == 0
    f = world_bundle.files(str(out), kind)
    assert all(os.path.isfile(p) for p in f.values())
    world = world_bundle.read(f["world"])
    mine = np.flipud(world.free)                       # row 0 at the bottom, as the readers have it
    for path in (f["world"], f["yaml"]):
        grid = ground_truth_grid.load_ground_truth(path, target_resolution=RES)
        assert grid.resolution == pytest.approx(RES)
        assert grid.origin == pytest.approx(world.origin)
        assert (grid.free == mine).all()
        assert grid.start == pytest.approx(world.start_pose, abs=1e-3)
    assert stage_world.load_stage_world(f["world"]).robot_pose == pytest.approx(world.start_pose, abs=1e-3)
    grid = map_io.load_map(f["yaml"])
    assert ((grid.data == 0) == mine).all() and not (grid.data == -1).any()
    # The rooms JSON and the label image in the bundled worlds' format.
    doc = json.load(open(f["rooms"]))
    for key in ("world", "resolution", "origin", "rooms", "start_pose", "free_area_m2",
                "robot_reachable_area_m2", "n_rooms", "n_halls", "n_corridors"):
        assert key in doc
    assert doc["n_rooms"] == 2 and doc["free_area_m2"] == pytest.approx(world.free_area_m2(), abs=0.05)
    assert set(doc["rooms"][0]) >= {"id", "kind", "polygon", "area_m2"}
    assert cv2.imread(f["labels"], cv2.IMREAD_UNCHANGED).dtype == np.uint16


def one_line_error(capsys, argv, message):
    assert main(argv) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("import_floorplan: ") and message in err, err


def test_bad_input_ends_with_one_line_and_status_1(tmp_path, capsys):
    plan, gt = write_plan(tmp_path, "scan")
    out = str(tmp_path / "out")
    grey = np.full((H, W), 205, np.uint8)
    cv2.imwrite(str(tmp_path / "grey.png"), grey)
    cv2.imwrite(str(tmp_path / "small_gt.png"), grey[:30])
    (tmp_path / "junk.png").write_bytes(b"not a png")
    one_line_error(capsys, [str(tmp_path / "grey.png"), "--gt", gt, "--out", out], "no free pixel")
    one_line_error(capsys, [plan, "--gt", str(tmp_path / "small_gt.png"), "--out", out], "80x30 px, the map")
    one_line_error(capsys, [str(tmp_path / "junk.png"), "--gt", gt, "--out", out], "map image %s: not an image" % (tmp_path / "junk.png"))
    one_line_error(capsys, [plan, "--gt", str(tmp_path / "nothere.png"), "--out", out],
                   "ground-truth image %s: no such file" % (tmp_path / "nothere.png"))
    for res in ("0", "-0.05", "abc", "nan"):
        one_line_error(capsys, [plan, "--gt", gt, "--resolution", res, "--out", out], "--resolution")
    one_line_error(capsys, [plan, "--out", out], "--gt GT")
    one_line_error(capsys, ["--batch", str(tmp_path / "nothere")], "not a folder")
    assert not os.path.exists(out)


def test_batch_imports_pairs_writes_an_index_and_skips_up_to_date_plans(tmp_path, capsys):
    src, cache = tmp_path / "plans", tmp_path / "cache"
    src.mkdir()
    for kind in ("drawn", "scan"):
        write_plan(src, kind)
    cv2.imwrite(str(src / "lonely.png"), draw("scan")[0])           # a plan without its GT
    assert main(["--batch", str(src), "--out", str(cache), "--resolution", str(RES)]) == 1
    assert "lonely.png has no lonely_gt_segmentation.png" in capsys.readouterr().err
    os.remove(str(src / "lonely.png"))
    assert main(["--batch", str(src), "--out", str(cache), "--resolution", str(RES)]) == 0
    assert "(0 imported, 2 up to date, 0 failed)" in capsys.readouterr().out
    rows = list(csv.DictReader(open(str(cache / "index.csv"))))
    assert [r["name"] for r in rows] == ["drawn", "scan"]
    for row in rows:
        world = world_bundle.read(row["world"])
        assert float(row["free_area_m2"]) == pytest.approx(world.free_area_m2(), abs=0.05)
        assert (float(row["start_x"]), float(row["start_y"])) == pytest.approx(world.start_pose[:2])
        assert int(row["gt_rooms"]) == len(world.rooms) == 2
        assert (int(row["source_width_px"]), int(row["source_height_px"])) == (W, H)
        assert row["world"].endswith(os.path.join(row["name"], row["name"] + ".world"))
    world_file = str(cache / "scan" / "scan.world")
    before = os.path.getmtime(world_file)
    # A newer input is imported again; a changed resolution too; --force always.
    os.utime(str(src / "scan_gt_segmentation.png"), (before + 10, before + 10))
    assert main(["--batch", str(src), "--out", str(cache), "--resolution", str(RES)]) == 0
    assert "(1 imported, 1 up to date, 0 failed)" in capsys.readouterr().out
    assert main(["--batch", str(src), "--out", str(cache), "--resolution", "0.05"]) == 0
    assert "(2 imported, 0 up to date" in capsys.readouterr().out
    assert main(["--batch", str(src), "--out", str(cache), "--resolution", "0.05", "--force"]) == 0
    assert "(2 imported, 0 up to date" in capsys.readouterr().out
