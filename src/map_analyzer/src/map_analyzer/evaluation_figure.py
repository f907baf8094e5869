"""A small figure of one evaluation: true rooms above, predicted rooms below, misses marked.

Top: the true rooms on the map; a fully seen room that some predicted room matches has the
colour it shares with its match, an unmatched one red with a red outline, a partially seen
one pale blue. Bottom: the map as the pipeline saw it (unknown grey), the predicted rooms
(a match in its true room's colour, an unmatched judged room red, a room
judged on partially seen rooms outlined orange), the representative lines thin blue.
"""
import colorsys

import cv2
import numpy as np

RED = (40, 40, 220)
PINK = (170, 170, 255)
ORANGE = (0, 140, 255)


def _colour(k):
    r, g, b = colorsys.hsv_to_rgb((k * 0.618034) % 1.0, 0.45, 0.92)
    return int(b * 255), int(g * 255), int(r * 255)


def _base(data, shape):
    """Map image at the figure's size in three flat tones (few colours keep the PNG small):
    a pixel is wall when a fifth of its cells are, so thin walls survive the downscaling."""
    size = (shape[1], shape[0])
    wall = cv2.resize((data >= 65).astype(np.float32), size, interpolation=cv2.INTER_AREA) > 0.2
    unknown = cv2.resize((data < 0).astype(np.float32), size, interpolation=cv2.INTER_AREA) > 0.5
    img = np.full(shape, 255, np.uint8)
    img[unknown] = 150
    img[wall] = 0
    return cv2.cvtColor(img, cv2.COLOR_GRAY2BGR), wall


def _poly_px(geom, res, scale):
    out = []
    for g in getattr(geom, "geoms", [geom]):
        if g.is_empty or g.geom_type != "Polygon":
            continue
        out.append(np.round(np.asarray(g.exterior.coords) / res * scale * 16.0).astype(np.int32))
    return out


def render_evaluation(true_data, labels, grid, result, scores, title="", width=600):
    """BGR image `width` pixels wide (y up), two panels and a title line."""
    h, w = labels.shape
    scale = width / float(w)
    shape = (max(1, int(round(h * scale))), width)
    res = grid.resolution
    match = {g: p for p, g, _ in scores["match"]}
    colour_of_pred = {p: _colour(g) for p, g, _ in scores["match"]}
    lab = cv2.resize(labels.astype(np.float32), (shape[1], shape[0]), interpolation=cv2.INTER_NEAREST).astype(int)

    top, top_wall = _base(true_data, shape)
    fill = top.copy()
    part_ids = [r["id"] for r in scores["partial_rooms"]]
    for g in match:
        fill[lab == g] = _colour(g)
    for g in part_ids:
        fill[lab == g] = (235, 215, 190)
    for g in scores["unmatched_true"]:
        fill[lab == g] = PINK
    top = np.where(((lab > 0) & ~top_wall)[:, :, None], fill, top)
    for g in scores["unmatched_true"]:
        m = (lab == g).astype(np.uint8)
        cnts, _ = cv2.findContours(m, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        cv2.drawContours(top, cnts, -1, RED, 1)

    bot, walls = _base(grid.data, shape)
    fill = bot.copy()
    unmatched = set(scores["unmatched_pred"])
    for k, r in enumerate(result.rooms):
        px = _poly_px(r.polygon, res, scale)
        if k in colour_of_pred:
            cv2.fillPoly(fill, px, colour_of_pred[k], shift=4)
        elif k in unmatched:
            cv2.fillPoly(fill, px, PINK, shift=4)
        else:
            cv2.fillPoly(fill, px, (210, 235, 250), shift=4)
    # Over unknown cells (a predicted extension) the room colour is darkened, not hidden.
    dark = (fill.astype(np.uint16) * 3 // 4).astype(np.uint8)
    filled = (fill != bot).any(axis=2)
    bot = np.where((bot[:, :, 0] == 255)[:, :, None], fill, np.where(filled[:, :, None], dark, bot))
    bot[walls] = 0
    for ln in result.lines or []:
        p = ln.offset * ln.normal
        d = 1e4 * ln.direction
        a = np.round((p - d) / res * scale * 16.0).astype(np.int32)
        b = np.round((p + d) / res * scale * 16.0).astype(np.int32)
        cv2.line(bot, tuple(int(v) for v in a), tuple(int(v) for v in b), (230, 150, 60), 1, cv2.LINE_8, shift=4)
    for k, r in enumerate(result.rooms):
        colour = RED if k in unmatched else ORANGE if k not in colour_of_pred else (90, 90, 90)
        cv2.polylines(bot, _poly_px(r.polygon, res, scale), True, colour, 1, cv2.LINE_8, shift=4)

    top, bot = top[::-1], bot[::-1]
    head = np.full((22, width, 3), 255, np.uint8)
    cv2.putText(head, title, (4, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1, cv2.LINE_8)
    sep = np.full((4, width, 3), 255, np.uint8)
    return np.ascontiguousarray(np.vstack([head, top, sep, bot]))
