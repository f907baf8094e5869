"""Short open tour through waypoints from a fixed start: nearest neighbour, then 2-opt (TSP heuristics)."""
import numpy as np


def nearest_neighbour(distances, start=0):
    n = len(distances)
    order, left = [start], set(range(n)) - {start}
    while left:
        here = order[-1]
        nxt = min(left, key=lambda j: (distances[here][j], j))
        order.append(nxt)
        left.remove(nxt)
    return order


def path_length(distances, order):
    return float(sum(distances[a][b] for a, b in zip(order, order[1:])))


def two_opt(distances, order, max_passes=100):
    """Reverse segments while that shortens the open path; the first node (the start) stays first."""
    d = np.asarray(distances, dtype=float)
    order = list(order)
    n = len(order)
    for _ in range(max_passes):
        improved = False
        for i in range(1, n - 1):
            for j in range(i + 1, n):
                a, b = order[i - 1], order[i]
                c = order[j]
                before = d[a, b] + (d[c, order[j + 1]] if j + 1 < n else 0.0)
                after = d[a, c] + (d[b, order[j + 1]] if j + 1 < n else 0.0)
                if after < before - 1e-9:
                    order[i:j + 1] = reversed(order[i:j + 1])
                    improved = True
        if not improved:
            break
    return order


def short_tour(distances, start=0):
    """(order starting at `start`, length) of an open path visiting every node once."""
    order = two_opt(distances, nearest_neighbour(distances, start))
    return order, path_length(distances, order)
