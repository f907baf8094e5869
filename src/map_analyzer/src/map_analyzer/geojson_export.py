"""rooms.geojson (doc/interfaces.md): a FeatureCollection of room Polygons in map-frame metres."""
import json

from .pipeline import polygon_rings


def _ring_map(grid, ring):
    pts = grid.to_map(ring).tolist()
    return pts + [pts[0]] if pts else pts


def rooms_feature_collection(grid, result):
    feats = []
    for k, r in enumerate(result.rooms):
        rings = polygon_rings(r.polygon)
        if not rings:
            continue
        fid = result.frontier_ids[r.frontier] if r.frontier >= 0 else -1
        feats.append({
            "type": "Feature",
            "geometry": {"type": "Polygon", "coordinates": [_ring_map(grid, rings[0])]},
            "properties": {"id": k, "partial": bool(r.partial), "predicted": bool(r.predicted),
                           "frontier_id": int(fid), "real_area": round(r.real_area, 4),
                           "external_area": round(r.external_area, 4)},
        })
    return {"type": "FeatureCollection", "features": feats}


def write_geojson(path, grid, result):
    with open(path, "w") as f:
        json.dump(rooms_feature_collection(grid, result), f, indent=1)
