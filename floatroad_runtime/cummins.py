"""Frequency-domain view of the Cummins model (frequency-dependent radiation, BEM issue).

    (M + A_inf) y'' + (C + D_r) y' + C_r x_r + K y = F,   x_r' = A_r x_r + B_r y'

gives, for y = Y e^{s t}, the dynamic stiffness S(s) = K + s (C + G(s)) + s^2 (M + A_inf) with
the memory transfer G(s) = C_r (s I - A_r)^-1 B_r + D_r; on s = i omega, G = B(omega) +
i omega (A(omega) - A_inf) reproduces the fitted BEM damping and added mass.
"""

from __future__ import annotations

import numpy as np

from floatroad_runtime.errors import InputError
from floatroad_runtime.model import Model


def _radiation(model: Model):
    if model.radiation is None:
        raise InputError("hydro", "constant coefficients",
                         "a road with frequency-dependent radiation (Cummins model)")
    return model.radiation


def memory_transfer(model: Model, s: complex) -> np.ndarray:
    """G(s) = C_r (s I - A_r)^-1 B_r + D_r, (n, n)."""
    r = _radiation(model)
    a_r = np.asarray(r.a_r)
    return np.asarray(r.c_r) @ np.linalg.solve(s * np.eye(a_r.shape[0]) - a_r,
                                               np.asarray(r.b_r)) + np.asarray(r.d_r)


def dynamic_stiffness(model: Model, s: complex) -> np.ndarray:
    """S(s) = K + s (C + G(s)) + s^2 (M + A_inf); S(i omega) y = F for harmonic loads."""
    r = _radiation(model)
    M = model.M.toarray() + np.asarray(r.a_inf)
    return model.K.toarray() + s * (model.C.toarray() + memory_transfer(model, s)) + s**2 * M
