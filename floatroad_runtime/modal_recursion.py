"""The uniform-grid modal recurrence of the ``exact`` method, compiled with numba.

Every mode j advances as z_{k+1} = p_j z_k + u_{k,j} with p_j = e^{lambda_j dt} (first-order hold,
docs/theory.md). One pass over the steps updates all modes (contiguous rows), 30-50x faster than
one ``scipy.signal.lfilter`` per mode.
"""

from __future__ import annotations

import numpy as np

from floatroad_runtime.jit import njit_cached


@njit_cached
def _advance(pole_r, pole_c, u, out):   # pragma: no cover - compiled
    n_steps, n_r, n_c = u.shape[0], pole_r.size, pole_c.size
    z_r = np.zeros(n_r)
    z_c = np.zeros(n_c, dtype=np.complex128)
    for k in range(n_steps):
        for j in range(n_r):
            z_r[j] = pole_r[j] * z_r[j] + u[k, j]
            out[k + 1, j] = z_r[j]
        for j in range(n_c):
            z_c[j] = pole_c[j] * z_c[j] + complex(u[k, n_r + j], u[k, n_r + n_c + j])
            out[k + 1, n_r + j] = z_c[j].real
            out[k + 1, n_r + n_c + j] = z_c[j].imag


def modal_recurrence(pole_r: np.ndarray, pole_c: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Modal coordinates from rest on the grid, (n_steps + 1, n_r + 2 n_c) real, laid out as
    [real modes | Re complex modes | Im complex modes].

    pole_r (n_r,), pole_c (n_c,) : p = e^{lambda dt} of the real and the complex modes.
    u (n_steps, n_r + 2 n_c) : the load increments u_k of each step, in the same layout.
    """
    out = np.zeros((u.shape[0] + 1, u.shape[1]))
    _advance(np.ascontiguousarray(pole_r, dtype=float),
             np.ascontiguousarray(pole_c, dtype=complex), np.ascontiguousarray(u, dtype=float),
             out)
    return out
