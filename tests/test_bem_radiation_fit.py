"""State-space fit of the radiation kernel on a synthetic passive system with known answer.

The synthetic kernel is that of ``G(s) = sum_k u_k u_k^T s / (s^2 + 2 zeta_k w_k s + w_k^2)``,
positive real and with G(0) = 0 like a radiation impedance; no Capytaine needed.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla

from floatroad_runtime.hydro.bem.radiation_fit import (
    FitSettings,
    enforce_passivity,
    fit_radiation,
    passivity_margin,
    r_squared,
    retardation_kernel,
)


def _synthetic(n: int = 4, modes: int = 4, seed: int = 1):
    rng = np.random.default_rng(seed)
    blocks, bs, cs = [], [], []
    for _ in range(modes):
        w, zeta = rng.uniform(0.8, 4.0), rng.uniform(0.2, 0.6)
        u = rng.normal(size=n) * 1e3
        blocks.append(np.array([[0.0, 1.0], [-w * w, -2 * zeta * w]]))
        bs.append(np.outer([0.0, 1.0], u))
        cs.append(np.outer(u, [0.0, 1.0]))
    return sla.block_diag(*blocks), np.vstack(bs), np.hstack(cs)


def _response(a, b, c, omegas):
    return np.array([c @ np.linalg.solve(1j * w * np.eye(a.shape[0]) - a, b) for w in omegas])


@pytest.fixture(scope="module")
def synthetic_fit():
    a, b, c = _synthetic()
    omegas = np.arange(0.1, 20.0001, 0.1)
    g = _response(a, b, c, omegas)
    a_inf = np.diag([5e3, 6e3, 7e3, 8e3])
    damping, added = g.real, a_inf + g.imag / omegas[:, None, None]
    settings = FitSettings(t_max=15.0, r2_target=0.999, tail_power=None)
    model, info = fit_radiation(omegas, added, damping, settings)
    return model, info, (a, b, c), omegas, damping, added, a_inf


def test_retardation_kernel_matches_analytic_kernel():
    """Truncation at 200 rad/s leaves a tail of (2/pi) int 2 zeta w / omega^2 ~ 0.6 % at t = 0."""
    a, b, c = _synthetic()
    omegas = np.arange(0.05, 200.0001, 0.05)
    times = np.arange(0.0, 10.0, 0.25)
    kernel = retardation_kernel(omegas, _response(a, b, c, omegas).real, times)
    exact = np.array([c @ sla.expm(a * t) @ b for t in times])
    assert np.abs(kernel - exact).max() < 0.01 * np.abs(exact).max()


def test_fit_reaches_stated_r2_and_is_stable_and_passive(synthetic_fit):
    model, info, *_ = synthetic_fit
    assert model.r2_kernel >= 0.999
    assert np.linalg.eigvals(model.a_r).real.max() < 0.0
    assert model.passive
    margin, _, _ = passivity_margin(model.a_r, model.b_r, model.c_r, model.d_r,
                                    np.logspace(-3, 3, 4000))
    assert margin >= -1e-9 * np.abs(model.c_r @ model.b_r).max()


def test_fitted_frequency_response_matches_coefficients(synthetic_fit):
    model, _, _, omegas, damping, added, a_inf = synthetic_fit
    assert r_squared(damping, model.damping(omegas)) >= 0.999
    assert r_squared(added, model.added_mass(omegas)) >= 0.999
    assert np.abs(model.a_inf - a_inf).max() < 0.01 * np.abs(added).max()


def test_enforce_passivity_removes_a_violation():
    a, b, c = _synthetic(n=2, modes=2, seed=3)
    c_bad = c.copy()
    c_bad[0] *= -0.3           # breaks positive realness
    grid = np.logspace(-2, 2, 800)
    d = np.zeros((2, 2))
    before, _, _ = passivity_margin(a, b, c_bad, d, grid)
    assert before < 0.0
    c_fixed = enforce_passivity(a, b, c_bad, d, grid, scale=np.abs(c_bad @ b).max())
    after, _, _ = passivity_margin(a, b, c_fixed, d, grid)
    assert after >= 0.0
