"""Road geometries and sweep defaults used by the BEM benchmark, docs and CLI."""

from __future__ import annotations

import numpy as np

#: Thesis-final road (Kaspers 2010, §9.2): N = 20, L_2 = L_19 = 5.5 m, the rest 4.5 m.
THESIS_FINAL = {
    "lengths": tuple([4.5, 5.5] + [4.5] * 16 + [5.5, 4.5]),
    "width": 5.4,
    "height": 1.6,
    "density": 102.5,
    "depth": 1.6,
}


def default_omegas() -> np.ndarray:
    """0.5 .. 5.5 rad/s in steps of 0.25 rad/s (21 frequencies).

    Covers the pontoons' natural frequencies (2-3 rad/s) with margin and the step resolves
    kernels up to pi / 0.25 = 12.6 s. It stops at 5.5 rad/s because on the thesis-final road
    (0.35 m panels, no lid) B(omega) turns indefinite at 5.75 and 6 rad/s (smallest eigenvalue
    -12 % and -38 % of max |B|: the mesh resolves waves down to 8 panel radii only up to about
    6 rad/s, and the first irregular frequency shows from about 6.75 rad/s; docs/bem.md); B is
    continued above by the tail of the kernel fit. It starts at 0.5 rad/s because Capytaine's
    finite-depth Green function (Delhommeau) refuses k h < 0.1, i.e. omega < 0.25 rad/s at
    H0 = 1.6 m, and is inaccurate close to that limit.
    """
    return np.round(np.arange(0.5, 5.5001, 0.25), 10)
