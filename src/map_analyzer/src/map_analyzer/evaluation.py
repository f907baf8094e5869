"""Room-segmentation accuracy against a ground-truth label image.

Predicted room polygons are rasterized on the label image's grid; both segmentations are
compared on the ground truth's room cells (label > 0), so the half walls a room polygon
includes (faces end on wall centre lines) neither help nor hurt. Rooms are matched one to one
by the Hungarian method on IoU; a match counts when IoU >= the threshold (0.5).
precision = matches / predicted rooms, recall = matches / true rooms,
mean IoU = mean over true rooms of the IoU of their match (0 when unmatched).
"""
import cv2
import numpy as np
from scipy.optimize import linear_sum_assignment


def rasterize_polygons(polys, shape, resolution):
    """Label image (0 = none, k = polygon k-1) of polygons in grid metres; later ones win overlaps."""
    out = np.zeros(shape, dtype=np.int32)
    for k, poly in enumerate(polys, start=1):
        for g in getattr(poly, "geoms", [poly]):
            if g.is_empty:
                continue
            ext = np.round(np.asarray(g.exterior.coords) / resolution * 16.0 - 8.0).astype(np.int32)
            cv2.fillPoly(out, [ext], k, shift=4)
            for hole in g.interiors:
                h = np.round(np.asarray(hole.coords) / resolution * 16.0 - 8.0).astype(np.int32)
                cv2.fillPoly(out, [h], 0, shift=4)
    return out


def iou_matrix(pred_labels, gt_labels, n_pred, n_gt, domain=None):
    if domain is None:
        domain = gt_labels > 0
    p = pred_labels[domain].astype(np.int64)
    g = gt_labels[domain].astype(np.int64)
    joint = np.bincount(p * (n_gt + 1) + g, minlength=(n_pred + 1) * (n_gt + 1)).reshape(n_pred + 1, n_gt + 1)
    inter = joint[1:, 1:].astype(float)
    sp = joint[1:, :].sum(axis=1)[:, None]
    sg = joint[:, 1:].sum(axis=0)[None, :]
    union = sp + sg - inter
    return np.where(union > 0, inter / np.maximum(union, 1), 0.0)


def match_rooms(iou, threshold=0.5):
    """Return (precision, recall, mean IoU over true rooms, list of (pred, gt, iou) matches)."""
    n_pred, n_gt = iou.shape
    if n_pred == 0 or n_gt == 0:
        return 0.0, 0.0, 0.0, []
    rows, cols = linear_sum_assignment(-iou)
    matches = [(int(r), int(c), float(iou[r, c])) for r, c in zip(rows, cols) if iou[r, c] >= threshold]
    per_gt = np.zeros(n_gt)
    for r, c, v in matches:
        per_gt[c] = v
    return len(matches) / n_pred, len(matches) / n_gt, float(per_gt.mean()), matches


def evaluate(polys, gt_labels, resolution, threshold=0.5):
    """Polygons (grid metres) against a label image on the same grid -> dict of measures."""
    gt_ids = np.unique(gt_labels[gt_labels > 0])
    remap = np.zeros(int(gt_labels.max()) + 1, dtype=np.int64)
    remap[gt_ids] = np.arange(1, gt_ids.size + 1)
    gt = remap[gt_labels]
    pred = rasterize_polygons(polys, gt_labels.shape, resolution)
    iou = iou_matrix(pred, gt, len(polys), gt_ids.size)
    prec, rec, miou, matches = match_rooms(iou, threshold)
    return {"precision": prec, "recall": rec, "mean_iou": miou, "n_pred": len(polys),
            "n_true": int(gt_ids.size), "matches": len(matches), "iou": iou, "gt_ids": gt_ids}


def best_iou_per_true_room(polys, gt_labels, resolution, room_ids):
    """Best IoU of any polygon with each listed true room (for predicted vs observed-only)."""
    pred = rasterize_polygons(polys, gt_labels.shape, resolution)
    out = {}
    for k in room_ids:
        t = gt_labels == k
        best = 0.0
        ids, cnt = np.unique(pred[t], return_counts=True)
        for i, c in zip(ids, cnt):
            if i == 0:
                continue
            p = (pred == i) & (gt_labels > 0)
            best = max(best, c / float((p | t).sum()))
        out[int(k)] = best
    return out
