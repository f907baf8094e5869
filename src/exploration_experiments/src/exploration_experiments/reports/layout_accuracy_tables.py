"""The aggregate tables and the figure of layout_accuracy: the per-room rows (layout_accuracy.score_layout plus
world, strategy, seed, level) summarised by explored-% level, by world and by strategy.

Partial rooms (`partial` 1) are the ones whose area the exploration uses (thesis §4.3.5); the completely
seen rooms are the reference: what the same matching gives where nothing had to be predicted. Unmatched rooms
(no overlap with any true room) are counted and left out of the medians.
"""
import math

import numpy as np

WITHIN = 0.2          # "right area": |ratio - 1| <= 20 %
KNOWN_BINS = (0.25, 0.5, 0.75, 0.9)   # the true room's known share in the snapshot
GAIN_MIN_UNKNOWN_M2 = 1.0


def _num(value):
    if value is None or value == "":
        return None
    value = float(value)
    return value if math.isfinite(value) else None


def quartiles(values):
    """(q1, median, q3) of the finite values, None when there is none."""
    values = [v for v in (_num(x) for x in values) if v is not None]
    if not values:
        return None
    q1, q2, q3 = np.percentile(values, [25, 50, 75])
    return float(q1), float(q2), float(q3)


def _share(flags):
    flags = list(flags)
    return sum(flags) / len(flags) if flags else None


def summarise(rows):
    """Aggregate of some rows (any mix): counts, and for the matched partial and completely seen rooms the
    quartiles of the area ratio and IoU, the share within ±20 % of the true area, the kind of the match,
    the median over- / under-prediction and the gain check (real_area against the true room's unknown m²)."""
    partial = [r for r in rows if int(r["partial"])]
    full = [r for r in rows if not int(r["partial"])]
    pm = [r for r in partial if r["gt_id"] not in (None, "")]
    fm = [r for r in full if r["gt_id"] not in (None, "")]
    ratios = [_num(r["area_ratio"]) for r in pm]
    gain = [_num(r["real_area_m2"]) / _num(r["gt_unknown_m2"]) for r in pm
            if _num(r.get("gt_unknown_m2")) is not None and _num(r["gt_unknown_m2"]) >= GAIN_MIN_UNKNOWN_M2]
    return {
        "snapshots": len({(r["world"], r["strategy"], r["seed"], r["level"]) for r in rows}),
        "rooms": len(rows), "partial": len(partial), "partial_unmatched": len(partial) - len(pm),
        "partial_predicted": sum(int(r["predicted"]) for r in partial),
        "ratio": quartiles(ratios), "iou": quartiles(r["iou"] for r in pm),
        "within": _share(v is not None and abs(v - 1.0) <= WITHIN for v in ratios),
        "too_big": _share(v is not None and v > 1.0 + WITHIN for v in ratios),
        "too_small": _share(v is not None and v < 1.0 - WITHIN for v in ratios),
        "corridor": _share(r["gt_kind"] == "corridor" for r in pm),
        "hall": _share(r["gt_kind"] == "hall" for r in pm),
        "over": quartiles(_num(r["over_other_share"]) + _num(r["over_outside_share"]) for r in pm),
        "outside": quartiles(r["over_outside_share"] for r in pm),
        "under": quartiles(r["under_share"] for r in pm),
        "split": _share(int(r["gt_matches"]) > 1 for r in pm if r.get("gt_matches") not in (None, "")),
        "known": quartiles(r.get("gt_known_share") for r in pm),
        "gain": quartiles(gain), "gain_n": len(gain),
        "full": len(full), "full_unmatched": len(full) - len(fm),
        "full_ratio": quartiles(r["area_ratio"] for r in fm), "full_iou": quartiles(r["iou"] for r in fm),
        "full_within": _share(abs(_num(r["area_ratio"]) - 1.0) <= WITHIN for r in fm if _num(r["area_ratio"]) is not None),
    }


def known_bin(row):
    """Label of the known-share bin of a matched row's true room ('' when unmatched or not measured)."""
    share = _num(row.get("gt_known_share"))
    if share is None:
        return ""
    edges = (0.0,) + KNOWN_BINS + (1.0,)
    for k in range(len(edges) - 1):
        if share < edges[k + 1] or k == len(edges) - 2:
            return "%d-%d %%" % (100 * edges[k], 100 * edges[k + 1])
    return ""


def group(rows, key):
    """{key value: rows} in sorted key order."""
    out = {}
    for row in rows:
        out.setdefault(key(row), []).append(row)
    return dict(sorted(out.items()))


def _q(q, fmt="%.2f"):
    if q is None:
        return "–"
    return (fmt + " [" + fmt + ", " + fmt + "]") % (q[1], q[0], q[2])


def _pct(v):
    return "–" if v is None else "%.0f %%" % (100 * v)


HEADER = ("| %s | snapshots | partial rooms | unmatched | predicted (§4.3.4) | area ratio, median [q1, q3] | "
          "within ±20 %% | > +20 %% | < −20 %% | IoU, median [q1, q3] | match a corridor | a hall | "
          "full rooms | full IoU | full ratio |")


def table(groups, label):
    lines = [HEADER % label, "|" + "---|" * 15]
    for name, s in groups:
        lines.append("| %s | %d | %d | %d | %d | %s | %s | %s | %s | %s | %s | %s | %d | %s | %s |" % (
            name, s["snapshots"], s["partial"], s["partial_unmatched"], s["partial_predicted"], _q(s["ratio"]),
            _pct(s["within"]), _pct(s["too_big"]), _pct(s["too_small"]), _q(s["iou"]), _pct(s["corridor"]),
            _pct(s["hall"]), s["full"], _q(s["full_iou"]), _q(s["full_ratio"])))
    return lines


SHARE_HEADER = ("| %s | over-prediction: share of P outside its match | of it outside every true room | "
                "under-prediction: share of G outside P | match split among several rooms | "
                "known share of G | real_area / unknown m² of G (n) |")


def share_table(groups, label):
    lines = [SHARE_HEADER % label, "|" + "---|" * 7]
    for name, s in groups:
        lines.append("| %s | %s | %s | %s | %s | %s | %s (%d) |" % (
            name, _q(s["over"]), _q(s["outside"]), _q(s["under"]), _pct(s["split"]), _q(s["known"]),
            _q(s["gain"]), s["gain_n"]))
    return lines


def markdown(rows, header_lines=(), problems=()):
    """layout_accuracy.md: the tables by level, world and strategy, and what could not be scored."""
    everything = summarise(rows)
    by_level = [("%s %%" % k, summarise(v)) for k, v in group(rows, lambda r: int(r["level"])).items()]
    by_world = [(k, summarise(v)) for k, v in group(rows, lambda r: r["world"]).items()]
    by_strategy = [(k, summarise(v)) for k, v in group(rows, lambda r: r["strategy"]).items()]
    by_predicted = [("extended by §4.3.4" if k else "not extended", summarise(v))
                    for k, v in group([r for r in rows if int(r["partial"])], lambda r: int(r["predicted"])).items()]
    by_known = [(k, summarise(v)) for k, v in group([r for r in rows if int(r["partial"]) and known_bin(r)],
                                                    known_bin).items()]
    lines = ["# Layout accuracy: predicted rooms against the ground-truth rooms", ""]
    lines += list(header_lines)
    lines += ["", "P = a room's polygon (rooms.geojson, the prediction included), G = the true room it overlaps most. "
              "Area ratio = |P| / |G|, IoU = |P ∩ G| / |P ∪ G|; medians over the matched rooms. *Partial* rooms are "
              "those tied to a frontier (§4.3.2-4.3.3), *full* rooms the completely seen ones (the reference). "
              "real_area (§4.3.5) is the frontier's gain: the unknown m² inside P; the last column compares it with "
              "the unknown m² of the snapshot inside G, for the rooms whose G still had ≥ %.0f m² unknown." %
              GAIN_MIN_UNKNOWN_M2, "",
              "Totals: %d snapshots, %d rooms, %d partial (%d unmatched: no overlap with any true room), %d completely "
              "seen (%d unmatched)." % (everything["snapshots"], everything["rooms"], everything["partial"],
                                        everything["partial_unmatched"], everything["full"],
                                        everything["full_unmatched"]), ""]
    lines += ["## By explored %", ""] + table(by_level + [("all", everything)], "level") + [""]
    lines += share_table(by_level + [("all", everything)], "level") + [""]
    lines += ["## By world (all levels)", ""] + table(by_world, "world") + [""]
    lines += share_table(by_world, "world") + [""]
    lines += ["## Partial rooms by how much of their true room the snapshot knows", "",
              "The known share of G: its cells that are free or occupied in the snapshot (all worlds and levels).", ""]
    lines += table(by_known, "G known") + [""] + share_table(by_known, "G known") + [""]
    lines += ["## By strategy (all worlds and levels)", ""] + table(by_strategy, "strategy") + [""]
    lines += ["## Partial rooms extended by the geometric prediction or not", ""]
    lines += table(by_predicted, "partial rooms") + [""]
    if problems:
        lines += ["## Not scored (%d)" % len(problems), ""] + ["- %s" % p for p in problems] + [""]
    return "\n".join(lines)


def figure(rows, path):
    """Area ratio and IoU of the partial rooms against explored % (box plots), the completely seen rooms beside."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    levels = sorted({int(r["level"]) for r in rows})
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.6), dpi=90)
    for ax, column, label in ((axes[0], "area_ratio", "area ratio |P| / |G|"), (axes[1], "iou", "IoU(P, G)")):
        for offset, partial, colour in ((-0.18, 1, "tab:orange"), (0.18, 0, "tab:blue")):
            data = [[v for v in (_num(r[column]) for r in rows if int(r["level"]) == lv and int(r["partial"]) == partial
                                 and r["gt_id"] not in (None, "")) if v is not None] for lv in levels]
            keep = [k for k, d in enumerate(data) if d]
            if not keep:
                continue
            box = ax.boxplot([data[k] for k in keep], positions=[k + offset for k in keep], widths=0.3,
                             showfliers=False, patch_artist=True)
            for patch in box["boxes"]:
                patch.set_facecolor(colour)
                patch.set_alpha(0.6)
            ax.plot([], [], color=colour, lw=6, alpha=0.6, label="partial rooms" if partial else "completely seen")
        ax.set_xticks(range(len(levels)))
        ax.set_xticklabels(["%d" % lv for lv in levels])
        ax.set_xlabel("explored % of the snapshot")
        ax.set_ylabel(label)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_yscale("log")
    axes[0].set_yticks([0.25, 0.5, 1.0, 2.0])
    axes[0].set_yticklabels(["0.25", "0.5", "1", "2"])
    axes[0].minorticks_off()
    axes[0].axhline(1.0, color="k", lw=0.8)
    axes[0].axhspan(1 - WITHIN, 1 + WITHIN, color="green", alpha=0.12)
    axes[1].set_ylim(0, 1)
    axes[1].legend(loc="lower right", fontsize=8)
    fig.suptitle("map_analyzer rooms against the true rooms (boxes: quartiles, whiskers 1.5 IQR)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
