"""Dispersion roots (thesis App. IV.3, eqs IV.18-IV.19)."""

import numpy as np
import pytest

from floatroad_runtime.hydro.dispersion import (
    evanescent_roots,
    imaginary_roots,
    real_root,
    wavenumber,
)


@pytest.mark.parametrize("c, depth", [(1.0, 1.6), (0.7, 0.5), (0.95, 3.0)])
def test_roots_satisfy_dispersion_relation(c, depth):
    a0 = real_root(c, depth)
    assert c * a0 * np.tanh(a0 * depth) == pytest.approx(1.0, abs=1e-12)
    roots = imaginary_roots(c, depth, 40)
    residual = c * roots * np.tanh(roots * depth) - 1
    assert np.max(np.abs(residual)) < 1e-9
    kappa = roots.imag
    n = np.arange(1, 41)
    # one root per branch of tan, in order (the fsolve start n i pi/H of App. V.4 lands here)
    assert np.all(kappa > (n - 0.5) * np.pi / depth)
    assert np.all(kappa < n * np.pi / depth)


def test_wavenumber_deep_and_shallow_limits():
    g = 9.81
    omega = 8.0  # deep: k H >> 1
    assert wavenumber(omega, 50.0, g) == pytest.approx(omega**2 / g, rel=1e-10)
    omega = 0.05  # shallow: k = omega / sqrt(g H)
    assert wavenumber(omega, 1.1, g) == pytest.approx(omega / np.sqrt(g * 1.1), rel=1e-4)


def test_evanescent_roots_tend_to_n_pi_over_depth():
    k = evanescent_roots(2.0, 1.1, 200)
    # kappa_n H = n pi - K H/(n pi) + ...: within 0.01 of n pi at n = 200
    assert k[-1] * 1.1 / np.pi == pytest.approx(200, abs=0.01)
    assert k[-1] * 1.1 / np.pi < 200


def test_invalid_arguments_are_rejected():
    with pytest.raises(ValueError, match="c > 0"):
        real_root(-0.1, 1.0)
    with pytest.raises(ValueError, match="depth > 0"):
        evanescent_roots(1.0, 0.0, 3)
