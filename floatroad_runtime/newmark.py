"""Newmark average-acceleration (trapezoidal) stepping with a sparse LU: O(N) per step for long
roads, where the modal ``exact`` method (dense eigen-decomposition) does not scale.

    (K + 2/h C + 4/h^2 M) y_{n+1} = F_{n+1} + M (4/h^2 y_n + 4/h v_n + a_n) + C (2/h y_n + v_n)

Unconditionally stable and second-order accurate; grid steps touching a load event are split at
the event (with their own factorization), so no step crosses a load jump.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import scipy.sparse as sps
from scipy.sparse.linalg import splu

from floatroad_runtime.loads import LoadEvaluator
from floatroad_runtime.model import Model


def integrate_newmark(model: Model, loads: LoadEvaluator, t: np.ndarray, events: np.ndarray):
    """States on the grid ``t`` and at ``events`` (see :func:`simulate.simulate`)."""
    M, C, K = model.M.tocsc(), model.C.tocsc(), model.K.tocsc()
    n = model.n_dofs
    m_diag = model.M.diagonal()

    @lru_cache(maxsize=64)
    def factor(h: float):
        return splu(sps.csc_matrix(K + (2 / h) * C + (4 / h**2) * M))

    def step(y, v, a, h, f_next):
        rhs = f_next + M @ (4 / h**2 * y + 4 / h * v + a) + C @ (2 / h * y + v)
        y1 = factor(h).solve(rhs)
        v1 = 2 / h * (y1 - y) - v
        a1 = 4 / h**2 * (y1 - y) - 4 / h * v - a
        return y1, v1, a1

    dt = float(t[1] - t[0])
    bounds = np.concatenate(([t[0]], events, [t[-1]]))
    Y = np.zeros((t.size, n))
    V = np.zeros((t.size, n))
    EY = np.zeros((events.size, n))
    EV = np.zeros((events.size, n))
    y = np.zeros(n)
    v = np.zeros(n)
    for k in range(bounds.size - 1):
        lo, hi = bounds[k], bounds[k + 1]
        (f_lo,), (slope,) = loads.linear_pieces(lo, hi)
        a = (f_lo - C @ v - K @ y) / m_diag
        first = int(np.searchsorted(t, lo, side="right"))
        last = int(np.searchsorted(t, hi, side="right")) - 1
        times = np.concatenate(([lo], t[first:last + 1], [hi] if t[last] < hi else []))
        for j in range(1, times.size):
            h = float(times[j] - times[j - 1])
            h_key = dt if abs(h - dt) < 1e-12 * dt else h
            y, v, a = step(y, v, a, h_key, f_lo + slope * (times[j] - lo))
            g = first + j - 1
            if g <= last:
                Y[g], V[g] = y, v
        if k < events.size:
            EY[k], EV[k] = y, v
    return Y, V, EY, EV, {"factorizations": factor.cache_info().currsize}
