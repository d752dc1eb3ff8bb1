"""Minimum-cost bipartite matching (the Hungarian method) in numpy.

``linear_sum_assignment(cost)`` returns ``(rows, cols)`` like SciPy's function of that name,
which NAVSIM's agent loss calls: every row of a matrix with no more rows than columns is
assigned a distinct column so the summed cost is minimal; rows come back in increasing order.
SciPy is not a dependency of s2sim, hence this file; TransFuser's and S2-VLA's agent losses both
match with it. It is the O(n^2 m) shortest-augmenting-path form with row and column potentials.
"""

from __future__ import annotations

import numpy as np


def linear_sum_assignment(cost: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    matrix = np.asarray(cost, dtype=np.float64)
    if matrix.ndim != 2:
        raise ValueError(f"linear_sum_assignment: expected a 2-D cost matrix, got shape {matrix.shape}")
    if not np.all(np.isfinite(matrix)):
        raise ValueError("linear_sum_assignment: the cost matrix holds NaN or infinite entries")
    if matrix.shape[0] > matrix.shape[1]:
        cols, rows = linear_sum_assignment(matrix.T)
        order = np.argsort(rows)
        return rows[order], cols[order]
    n, m = matrix.shape
    if n == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    # Index 0 is a virtual column; row_of[j] is the 1-based row matched to column j (0 = none).
    u = np.zeros(n + 1)
    v = np.zeros(m + 1)
    row_of = np.zeros(m + 1, dtype=np.int64)
    way = np.zeros(m + 1, dtype=np.int64)
    for i in range(1, n + 1):
        row_of[0] = i
        j0 = 0
        min_slack = np.full(m + 1, np.inf)
        used = np.zeros(m + 1, dtype=bool)
        while True:
            used[j0] = True
            i0 = row_of[j0]
            slack = matrix[i0 - 1] - u[i0] - v[1:]
            free = ~used[1:]
            better = free & (slack < min_slack[1:])
            min_slack[1:][better] = slack[better]
            way[1:][better] = j0
            candidates = np.where(free, min_slack[1:], np.inf)
            j1 = int(np.argmin(candidates)) + 1
            delta = candidates[j1 - 1]
            u[row_of[used]] += delta
            v[used] -= delta
            min_slack[1:][free] -= delta
            j0 = j1
            if row_of[j0] == 0:
                break
        while j0 != 0:
            j1 = way[j0]
            row_of[j0] = row_of[j1]
            j0 = j1
    cols = np.nonzero(row_of[1:])[0]
    rows = row_of[1:][cols] - 1
    order = np.argsort(rows)
    return rows[order].astype(np.int64), cols[order].astype(np.int64)
