"""Rigid strip by eigenfunction matching: the four properties of issue item 2.

Pontoon of thesis §8.1: L0 = 3.5 m, h = 1.6 m, rho_0 = 102.5 kg/m^3 (draft 0.164 m), q0 = 1000.
"""

import numpy as np
import pytest

from floatroad_runtime.hydro.fem2d import solve_fem
from floatroad_runtime.hydro.radiation import coefficient_table
from floatroad_runtime.hydro.strip import heave_response, solve_strip

L0, DRAFT, MASS, Q0 = 3.5, 0.164, 102.5 * 1.6 * 3.5, 1000.0
DEPTHS = (1.1, 1.6)


def midpoint_deflection(period, depth, n_modes):
    sol = solve_strip(2 * np.pi / period, L0, DRAFT, depth, n_modes)
    return heave_response(sol, Q0, MASS)


@pytest.mark.parametrize("depth", DEPTHS)
@pytest.mark.parametrize("period", [1.0, 1.5, 2.0, 4.0])
def test_midpoint_deflection_converges_in_n_modes(period, depth):
    w50 = midpoint_deflection(period, depth, 50)
    w80 = midpoint_deflection(period, depth, 80)
    assert abs(w80 - w50) < 0.01 * abs(w80)


@pytest.mark.parametrize("depth", DEPTHS)
@pytest.mark.parametrize("period", [0.8, 1.5, 2.778, 6.0])
def test_radiated_power_equals_load_power(period, depth):
    omega = 2 * np.pi / period
    sol = solve_strip(omega, L0, DRAFT, depth, 80)
    w = heave_response(sol, Q0, MASS)
    p_in = 0.5 * np.real(Q0 * L0 * np.conj(1j * omega * w))          # load on the strip
    p_rad = sol.radiated_power_heave * abs(omega * w) ** 2           # flux to x = +-infinity
    assert p_in > 0
    assert p_rad == pytest.approx(p_in, rel=1e-3)
    # pitch: the same balance for unit pitch rate, 0.5 b55 = radiated power
    assert sol.radiated_power_pitch == pytest.approx(0.5 * sol.b55, rel=1e-3)


@pytest.mark.parametrize("depth", DEPTHS)
def test_long_period_limit_is_hydrostatic_deflection(depth):
    w_static = Q0 / (1000 * 9.81)
    errors = [abs(midpoint_deflection(T, depth, 50) / w_static - 1) for T in (30.0, 300.0, 3000.0)]
    # the phase lag omega b33 / (rho g L) vanishes like 1/T in shallow water
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 2e-3


@pytest.mark.parametrize("depth", DEPTHS)
def test_long_wave_heave_damping_matches_shallow_water_theory(depth):
    # Long waves: the flux V L/2 leaves each edge as a wave of speed c = sqrt(g H), edge pressure
    # rho c V (L/2)/H over the hull, so b33 -> rho L^2 sqrt(g/H) / 2 (error ~ T^-2).
    b_ref = 1000 * L0**2 * np.sqrt(9.81 / depth) / 2
    errors = [abs(solve_strip(2 * np.pi / T, L0, DRAFT, depth, 80).b33 / b_ref - 1)
              for T in (20.0, 60.0)]
    assert errors[1] < 1e-3
    assert errors[1] < errors[0] / 5


@pytest.mark.parametrize("depth", DEPTHS)
@pytest.mark.parametrize("period", [1.5, 2.5, 4.0, 8.0])
def test_agrees_with_independent_finite_element_solution(period, depth):
    omega = 2 * np.pi / period
    s = solve_strip(omega, L0, DRAFT, depth, 80)
    f = solve_fem(omega, L0, DRAFT, depth, h_fine=0.01)
    for key in ("a33", "b33", "a55", "b55"):
        assert getattr(f, key) == pytest.approx(getattr(s, key), rel=0.02), key
    mass = MASS
    Zs = 1000 * 9.81 * L0 - omega**2 * (mass + s.a33) + 1j * omega * s.b33
    Zf = 1000 * 9.81 * L0 - omega**2 * (mass + f.a33) + 1j * omega * f.b33
    assert abs(Zs / Zf - 1) < 0.02                     # midpoint deflection q0 L / Z


@pytest.mark.parametrize("period", [1.5, 3.0])
def test_hinge_pitch_transfer_agrees_with_fem_rotation_about_the_hinge(period):
    # radiation.py moves pitch to the hinge by a55 + a^2 a33 (no heave-pitch coupling for a
    # symmetric strip); the FEM rotates about x = -L/2 directly.
    omega = 2 * np.pi / period
    s = solve_strip(omega, L0, DRAFT, 1.1, 80)
    f = solve_fem(omega, L0, DRAFT, 1.1, h_fine=0.01, pivot_x=-L0 / 2)
    a = L0 / 2
    assert f.a55 == pytest.approx(s.a55 + a**2 * s.a33, rel=0.02)
    assert f.b55 == pytest.approx(s.b55 + a**2 * s.b33, rel=0.02)


@pytest.mark.parametrize("depth", DEPTHS)
def test_damping_is_nonnegative_from_half_to_eight_rad_per_s(depth):
    omegas = np.linspace(0.5, 8.0, 31)
    t = coefficient_table(omegas, L0, 5.4, 1.6, 102.5, depth)
    for key in ("c_d_heave", "c_d_pitch_centre", "c_d_pitch_hinge"):
        assert np.all(t[key] >= 0), key
    for key in ("m_f_heave", "m_f_pitch_centre", "m_f_pitch_hinge"):
        assert np.all(t[key] > 0), key


def test_zero_draft_dock_limit_is_continuous():
    omega = 2.5
    s0 = solve_strip(omega, L0, 0.0, 1.1, 60)
    s1 = solve_strip(omega, L0, 1e-4, 1.1, 60)
    assert s1.a33 == pytest.approx(s0.a33, rel=1e-3)
    assert s1.b33 == pytest.approx(s0.b33, rel=1e-3)


def test_invalid_geometry_is_rejected():
    with pytest.raises(ValueError, match="draft"):
        solve_strip(2.0, L0, 1.2, 1.1)
