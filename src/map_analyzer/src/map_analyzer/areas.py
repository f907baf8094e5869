"""Step 9 (thesis §4.3.5, §4.4): room polygons, real and external areas, gains, early stop.

Real area: unknown cells inside the room (unknown-pixel method).
External area: the room minus its intersection with the contour (contour method); the
contour's holes are filled, so unknown pockets enclosed by known cells count zero.
Both are measured on the face raster: a room is a union of faces, so per-face cell counts
(one bincount each) summed over the room's faces give them exactly, to a cell.
"""
import numpy as np
import shapely


def face_cell_counts(arr, img_unknown, contour_mask):
    lab = arr.labels.ravel()
    valid = lab >= 0
    f = arr.n_faces
    unknown = np.bincount(lab[valid], weights=img_unknown.ravel()[valid].astype(float), minlength=f)
    outside = np.bincount(lab[valid], weights=(1 - contour_mask.ravel()[valid]).astype(float), minlength=f)
    return unknown, outside


def room_polygon(arr, faces):
    # Faces tile the plane without overlap: the coverage union is exact and much faster.
    poly = shapely.coverage_union_all(np.asarray([arr.polygons[f] for f in faces], dtype=object))
    # Faces are exact tiles; merging them can leave collinear vertices at old nodes.
    return poly.simplify(1e-6)


def fill_room_geometry(rooms, arr, unknown_per_face, outside_per_face, resolution):
    cell = resolution * resolution
    for r in rooms:
        faces = sorted(r.faces)
        r.polygon = room_polygon(arr, faces)
        obs = sorted(r.observed_faces) if r.observed_faces else faces
        r.observed_polygon = r.polygon if obs == faces else room_polygon(arr, obs)
        r.real_area = float(unknown_per_face[faces].sum() * cell)
        r.external_area = float(outside_per_face[faces].sum() * cell)


def frontier_gains(rooms, frontier_ids):
    """Gain per frontier id tied to a partial room: that room's real area (§4.3.5), summed."""
    gains = {}
    for r in rooms:
        if r.partial and r.frontier >= 0:
            fid = frontier_ids[r.frontier]
            gains[fid] = gains.get(fid, 0.0) + r.real_area
    return gains


def early_stop(rooms, threshold):
    """True when a layout exists and every partial room's external area is below threshold (§4.4).

    An empty layout (nothing reconstructed yet) never stops the exploration.
    """
    return bool(rooms) and all(r.external_area < threshold for r in rooms if r.partial)
