"""Greedy set cover of the cells to see by viewpoints (the oracle's viewpoint selection).

Lazy greedy: a viewpoint's gain can only shrink as cells get covered, so a stale heap entry
is an upper bound and only the top needs re-evaluating (same picks as plain greedy,
ln(n)-approximation of the minimum number of viewpoints).
"""
import heapq

import numpy as np


def greedy_cover(sets, universe_size, initially_covered=None):
    """Pick indices of `sets` (arrays of element ids < universe_size) until nothing coverable is left.

    Returns (picked indices in pick order, bool covered mask).
    """
    covered = np.zeros(universe_size, dtype=bool)
    if initially_covered is not None:
        covered[initially_covered] = True
    heap = [(-len(s), i) for i, s in enumerate(sets) if len(s)]
    heapq.heapify(heap)
    picked = []
    while heap:
        _, index = heapq.heappop(heap)
        gain = int((~covered[sets[index]]).sum())
        if gain == 0:
            continue
        if heap and gain < -heap[0][0]:
            heapq.heappush(heap, (-gain, index))
            continue
        picked.append(index)
        covered[sets[index]] = True
    return picked, covered
