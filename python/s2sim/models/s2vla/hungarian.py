"""An exact minimum-cost bipartite matching (the Hungarian algorithm), numpy only.

python3-scipy is not one of s2sim's packages, so ``scipy.optimize.linear_sum_assignment`` is not
used; this is the O(n^2 m) shortest-augmenting-path form with row/column potentials, for the
30 x K cost matrices of the agent head. Its answer has the same form as scipy's: row indices in
increasing order and the column matched to each.
"""

from __future__ import annotations

import numpy as np


def linear_sum_assignment(cost: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows and columns of a minimum-cost matching of min(n, m) pairs of an (n, m) cost matrix."""
    matrix = np.asarray(cost, dtype=np.float64)
    if matrix.ndim != 2:
        raise ValueError(f"linear_sum_assignment: expected a 2-D cost matrix, got shape {matrix.shape}")
    if not np.all(np.isfinite(matrix)):
        raise ValueError("linear_sum_assignment: the cost matrix has NaN or infinite entries")
    n, m = matrix.shape
    if n == 0 or m == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    transposed = n > m
    if transposed:  # the algorithm below assigns every row, so rows must be the smaller side
        matrix = matrix.T
        n, m = m, n
    # 1-based arrays; column 0 is the virtual start of each augmenting path.
    u = np.zeros(n + 1)
    v = np.zeros(m + 1)
    row_of_col = np.zeros(m + 1, dtype=np.int64)
    for row in range(1, n + 1):
        row_of_col[0] = row
        col0 = 0
        min_slack = np.full(m + 1, np.inf)
        previous = np.zeros(m + 1, dtype=np.int64)
        used = np.zeros(m + 1, dtype=bool)
        while True:
            used[col0] = True
            r0 = row_of_col[col0]
            free = ~used[1:]
            slack = matrix[r0 - 1] - u[r0] - v[1:]
            better = free & (slack < min_slack[1:])
            min_slack[1:][better] = slack[better]
            previous[1:][better] = col0
            candidates = np.where(free, min_slack[1:], np.inf)
            col1 = int(np.argmin(candidates)) + 1
            delta = candidates[col1 - 1]
            u[row_of_col[used]] += delta
            v[used] -= delta
            min_slack[1:][free] -= delta
            col0 = col1
            if row_of_col[col0] == 0:
                break
        while col0:  # flip the augmenting path
            col1 = previous[col0]
            row_of_col[col0] = row_of_col[col1]
            col0 = col1
    cols = np.nonzero(row_of_col[1:])[0]
    rows = row_of_col[1:][cols] - 1
    if transposed:
        rows, cols = cols, rows
    order = np.argsort(rows)
    return rows[order].astype(np.int64), cols[order].astype(np.int64)
