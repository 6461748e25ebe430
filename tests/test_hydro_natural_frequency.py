"""Natural-frequency fixed point omega^2 = k/(m + a(omega)) (replaces thesis §9.2.1)."""

import numpy as np
import pytest

from floatroad_runtime.hydro.natural_frequency import FAMILIES, natural_frequency
from floatroad_runtime.hydro.radiation import pontoon_coefficients

PONTOON = dict(length=3.5, width=5.4, height=1.6, density=102.5)


@pytest.mark.parametrize("depth", [1.1, 1.6])
@pytest.mark.parametrize("family", FAMILIES)
def test_fixed_point_satisfies_the_mass_spring_equation(family, depth):
    r = natural_frequency(family, depth=depth, **PONTOON)
    c = pontoon_coefficients(r.omega, depth=depth, **PONTOON)
    L, h, B = 3.5, 1.6, 5.4
    rho0h, rg = 102.5 * 1.6, 1000 * 9.81
    # in the model's units (coefficients.py): mass and stiffness per pontoon
    if family == "heave":
        k, m = rg * B * L, B * L * (rho0h + c.m_f_heave)
    elif family == "pitch_centre":
        k, m = rg * B * L**3 / 12, B * L * (rho0h + c.m_f_pitch_centre) * (L**2 + h**2) / 12
    else:
        k, m = rg * B * L**3 / 3, B * L * (rho0h + c.m_f_pitch_hinge) * (4 * L**2 + h**2) / 12
    assert r.omega**2 * m == pytest.approx(k, rel=1e-8)
    assert r.period == pytest.approx(2 * np.pi / r.omega)
    assert r.c_d > 0 and 0 < r.damping_ratio < 1


def test_natural_period_differs_from_thesis_intersection():
    # Thesis §9.2.1: T_p = 2.778 s (heave) and 2.018 s (pitch). The radiation added mass gives
    # shorter periods (docs/hydro.md explains why); guard the direction and the size.
    heave = natural_frequency("heave", depth=1.1, **PONTOON)
    hinge = natural_frequency("pitch_hinge", depth=1.1, **PONTOON)
    assert 2.0 < heave.period < 2.778
    assert heave.m_f < 1753.9
    assert hinge.period > 2.018


def test_unknown_family_is_rejected():
    with pytest.raises(ValueError, match="family"):
        natural_frequency("roll", depth=1.1, **PONTOON)
