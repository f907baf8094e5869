"""Scores of one layout (pipeline result) on a partial map of a world with ground-truth rooms.

A true room's *seen fraction* is the part of its cells known in the map. On a map:

- the *fully seen* true rooms (seen >= `full_seen`, 0.95, and reachable from the start) are
  the ones the layout should reconstruct (§4.3.1): rooms are matched one to one (Hungarian on
  IoU, a match counts at IoU >= `iou`) on their cells; recall = matches / fully seen rooms,
  precision = matches / predicted rooms judged on them. A predicted room is judged there when
  more than half of its cells on true rooms lie in fully seen ones (or it covers no true room
  cell at all, a false room wherever it is); the others are about rooms still being seen and
  are scored below, not counted as false rooms. mIoU = mean over fully seen rooms of their
  match's IoU (0 unmatched). Fully explored, every reachable room is fully seen and every
  predicted room on true rooms is judged: the plain room-segmentation scores.
- every *partially seen* true room (seen between 5 and 95 %) gets the best IoU of any predicted
  room polygon with it (§4.3.3-4.3.4), and the best IoU of the observed-only polygons (each
  room before the geometric prediction, clipped to the explored contour): the bar to beat.
"""
import numpy as np

from .evaluation import best_iou_per_true_room, iou_matrix, match_rooms, rasterize_polygons


def seen_fractions(labels, known):
    """(room ids, fraction of each room's cells that is known)."""
    lab = labels.ravel()
    m = lab > 0
    total = np.bincount(lab[m], minlength=int(labels.max()) + 1)
    seen = np.bincount(lab[m], weights=known.ravel()[m].astype(float), minlength=total.size)
    ids = np.flatnonzero(total)
    return ids, seen[ids] / total[ids]


def score_layout(labels, reachable, grid, result, iou=0.5, full_seen=0.95, partial=(0.05, 0.95)):
    """Scores of `result` (predict_layout on `grid`) against the label image (same grid).

    `reachable`: free cells reachable from the start (rooms without any are never scored).
    Returns a dict; "match" lists (predicted room index, true room id, IoU) of the matches,
    "unmatched_true" / "unmatched_pred" the fully seen true rooms / judged predicted rooms
    without a match, "partial_rooms" one entry per partially seen true room.
    """
    res = grid.resolution
    known = grid.data != -1
    ids, seen = seen_fractions(labels, known)
    reach_ids = np.unique(labels[reachable & (labels > 0)])
    is_reach = np.isin(ids, reach_ids)
    full = ids[(seen >= full_seen) & is_reach]
    part = ids[(seen > partial[0]) & (seen < partial[1]) & is_reach]
    polys = [r.polygon for r in result.rooms]
    pred = rasterize_polygons(polys, labels.shape, res)
    on_rooms = labels > 0
    in_full = np.isin(labels, full)
    n = len(polys)
    cnt_all = np.bincount(pred[on_rooms], minlength=n + 1)[1:]
    cnt_full = np.bincount(pred[in_full], minlength=n + 1)[1:]
    judged = np.flatnonzero((cnt_all == 0) | (2 * cnt_full > cnt_all))
    remap_p = np.zeros(n + 1, dtype=np.int64)
    remap_p[judged + 1] = np.arange(1, judged.size + 1)
    remap_g = np.zeros(int(labels.max()) + 1, dtype=np.int64)
    remap_g[full] = np.arange(1, full.size + 1)
    m = iou_matrix(remap_p[pred], remap_g[labels], judged.size, full.size, domain=in_full)
    prec, rec, miou, matches = match_rooms(m, iou)
    match = [(int(judged[r]), int(full[c]), v) for r, c, v in matches]
    matched_p = {p for p, _, _ in match}
    matched_g = {g for _, g, _ in match}
    out = {
        "true_rooms": int(full.size), "pred_rooms": int(judged.size), "matches": len(match),
        "precision": prec, "recall": rec, "mean_iou": miou,
        "match": match,
        "unmatched_true": [int(g) for g in full if int(g) not in matched_g],
        "unmatched_pred": [int(p) for p in judged if int(p) not in matched_p],
        "partial_true_rooms": int(part.size),
        "partial_iou_predicted": None, "partial_iou_observed": None, "partial_rooms": [],
    }
    if part.size:
        pr = best_iou_per_true_room(polys, labels, res, part)
        clip = result.contour
        obs_polys = [r.observed_polygon.intersection(clip) if clip is not None else r.observed_polygon
                     for r in result.rooms]
        ob = best_iou_per_true_room(obs_polys, labels, res, part)
        out["partial_iou_predicted"] = float(np.mean(list(pr.values())))
        out["partial_iou_observed"] = float(np.mean(list(ob.values())))
        out["partial_rooms"] = [{"id": int(k), "seen": round(float(s), 3), "iou_predicted": round(pr[int(k)], 3),
                                 "iou_observed": round(ob[int(k)], 3)}
                                for k, s in zip(ids, seen) if k in set(part.tolist())]
    return out
