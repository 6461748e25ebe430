"""Natural-frequency fixed point ``omega^2 = k / (m + a(omega))`` (replaces thesis §9.2.1).

The thesis finds the period graphically, as the intersection of its wave-diffraction stiffness with
the mass-spring line of eq 9.2, then sets ``m_f = rho g/omega^2 - rho_0 h`` (eq 9.4). Here the
frequency-dependent added mass comes from the radiation problem and the scalar equation

``f(omega) = omega^2 (m + a(omega)) - k = 0``

is solved for each mode family (per metre of width) by the fixed-point iteration
``omega <- sqrt(k/(m + a(omega)))`` (it contracts because ``a`` varies slowly with omega),
accelerated by secant steps, with a bracketing Brent solve as fall-back:

=========== ========================= ===================================== =================
family      k                         m                                     a(omega)
=========== ========================= ===================================== =================
heave       ``rho g L``               ``rho_0 h L``                         ``a33``
pitch_centre ``rho g L^3/12``         ``rho_0 h L (L^2 + h^2)/12``          ``a55``
pitch_hinge ``rho g L^3/3``           ``rho_0 h L (4 L^2 + h^2)/12``        ``a55 + a33 L^2/4``
=========== ========================= ===================================== =================

which is the uncoupled single-pontoon form of the model's mass and stiffness matrices
(:mod:`floatroad_runtime.hydro.coefficients`, eqs 6.18 and 9.2-9.3 with k_d = rho g B).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from floatroad_runtime.hydro.radiation import PontoonCoefficients, pontoon_coefficients

FAMILIES = ("heave", "pitch_centre", "pitch_hinge")


@dataclass(frozen=True)
class NaturalFrequency:
    """Result of the fixed point for one mode family.

    Attributes
    ----------
    family : one of ``FAMILIES``; omega [rad/s]; period [s]
    m_f : added mass at omega in the model's units [kg/m^2]
    c_d : damping at omega in the model's units [Ns/m/m or Nms/rad/m]
    damping_ratio : ``c / (2 sqrt(k (m + a)))`` of the single-pontoon oscillator
    coefficients : all coefficients at omega
    """

    family: str
    omega: float
    period: float
    m_f: float
    c_d: float
    damping_ratio: float
    coefficients: PontoonCoefficients


def _stiffness_mass(family: str, L: float, h: float, rho0: float, rho: float,
                    g: float) -> tuple[float, float]:
    """Hydrostatic stiffness k and body mass/inertia m per metre width (module table)."""
    if family == "heave":
        return rho * g * L, rho0 * h * L
    if family == "pitch_centre":
        return rho * g * L**3 / 12, rho0 * h * L * (L**2 + h**2) / 12
    return rho * g * L**3 / 3, rho0 * h * L * (4 * L**2 + h**2) / 12


def _added(c: PontoonCoefficients, family: str, L: float) -> tuple[float, float]:
    """Added mass/inertia a and damping b per metre width for one family."""
    sol = c.solution
    if family == "heave":
        return sol.a33, sol.b33
    if family == "pitch_centre":
        return sol.a55, sol.b55
    a = 0.5 * L
    return sol.a55 + a**2 * sol.a33, sol.b55 + a**2 * sol.b33


def natural_frequency(family: str, length: float, width: float, height: float, density: float,
                      depth: float, water_density: float = 1000.0, g: float = 9.81,
                      n_modes: int = 80, bracket: tuple[float, float] = (0.05, 30.0),
                      xtol: float = 1e-10) -> NaturalFrequency:
    """Solve ``omega^2 (m + a(omega)) = k`` for one family (table in the module docstring)."""
    if family not in FAMILIES:
        raise ValueError(f"family = {family!r}; allowed: {', '.join(FAMILIES)}")

    def coeffs(w: float) -> PontoonCoefficients:
        return pontoon_coefficients(w, length, width, height, density, depth, water_density, g,
                                    n_modes)

    k, m = _stiffness_mass(family, length, height, density, water_density, g)

    def f(w: float) -> float:
        return w**2 * (m + _added(coeffs(w), family, length)[0]) / k - 1.0

    def step(w: float) -> float:
        return float(np.sqrt(k / (m + _added(coeffs(w), family, length)[0]))) - w

    # Fixed point accelerated by the secant method; plain fixed-point steps as safeguard.
    x0 = float(np.sqrt(k / m))          # no added mass: upper estimate
    r0 = step(x0)
    x1 = x0 + r0
    r1 = step(x1)
    for _ in range(60):
        if abs(r1) <= xtol * x1:
            break
        x2 = x1 - r1 * (x1 - x0) / (r1 - r0) if r1 != r0 else x1 + r1
        if not (np.isfinite(x2) and x2 > 0):
            x2 = x1 + r1
        x0, r0, x1 = x1, r1, x2
        r1 = step(x1)
    else:  # pragma: no cover - not met for physical added masses
        x1 = brentq(f, *bracket, xtol=xtol)
    w0 = x1
    c = coeffs(w0)
    a, b = _added(c, family, length)
    m_f, c_d = {"heave": (c.m_f_heave, c.c_d_heave),
                "pitch_centre": (c.m_f_pitch_centre, c.c_d_pitch_centre),
                "pitch_hinge": (c.m_f_pitch_hinge, c.c_d_pitch_hinge)}[family]
    return NaturalFrequency(family=family, omega=float(w0), period=float(2 * np.pi / w0),
                            m_f=float(m_f), c_d=float(c_d),
                            damping_ratio=float(b / (2 * np.sqrt(k * (m + a)))), coefficients=c)
