"""Pontoon hydrodynamic coefficients in the model's units, from the strip radiation problem.

Replaces thesis eqs 8.5-8.7 and 9.4 (which give ``m_f = rho g/omega^2 - rho_0 h`` identically, see
docs/hydro.md) by the radiation added mass and damping of :func:`strip.solve_strip`, converted with
the contract of :class:`floatroad_runtime.hydro.coefficients.HydroCoefficients` (strip theory:
3D coefficient = B times the 2D one):

* heave         ``m_f,w = a33 / L``                      [kg/m^2]
* heave damping ``c_d,w = B b33 / L``                    [Ns/m/m]
* pitch, intermediate pontoon (about its centre)
  ``m_f,theta = 12 a55 / (L (L^2 + h^2))``, ``c_d,theta = B b55 / L`` [Nms/rad/m]
* pitch, closing pontoon (about the hinge end, ``a = L/2`` from the centre)
  ``a55h = a55 + a^2 a33``, ``b55h = b55 + a^2 b33`` (heave-pitch coupling vanishes by symmetry),
  ``m_f,theta = 12 a55h / (L (4 L^2 + h^2))``, ``c_d,theta = B b55h / L``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from floatroad_runtime.hydro.strip import StripSolution, solve_strip


@dataclass(frozen=True)
class PontoonCoefficients:
    """Added mass and damping of one pontoon at one frequency, in the model's units.

    Attributes
    ----------
    omega : rad/s
    m_f_heave : kg/m^2;  c_d_heave : Ns/m/m
    m_f_pitch_centre, m_f_pitch_hinge : kg/m^2 (intermediate / closing pontoon)
    c_d_pitch_centre, c_d_pitch_hinge : Nms/rad/m
    solution : the underlying 2D radiation solution (per metre width)
    """

    omega: float
    m_f_heave: float
    c_d_heave: float
    m_f_pitch_centre: float
    c_d_pitch_centre: float
    m_f_pitch_hinge: float
    c_d_pitch_hinge: float
    solution: StripSolution


def draft_of(height: float, density: float, water_density: float) -> float:
    """Floating draft ``s = rho_0 h / rho`` [m] (thesis App. IV.2, ``d = rho_0 h/(rho l)``)."""
    return density * height / water_density


def convert(sol: StripSolution, width: float, height: float) -> PontoonCoefficients:
    """Convert a 2D radiation solution into the model's per-pontoon units (module docstring)."""
    L, B, h = sol.length, width, height
    a = 0.5 * L
    a55h = sol.a55 + a**2 * sol.a33
    b55h = sol.b55 + a**2 * sol.b33
    return PontoonCoefficients(
        omega=sol.omega,
        m_f_heave=sol.a33 / L, c_d_heave=B * sol.b33 / L,
        m_f_pitch_centre=12 * sol.a55 / (L * (L**2 + h**2)), c_d_pitch_centre=B * sol.b55 / L,
        m_f_pitch_hinge=12 * a55h / (L * (4 * L**2 + h**2)), c_d_pitch_hinge=B * b55h / L,
        solution=sol)


def pontoon_coefficients(omega: float, length: float, width: float, height: float, density: float,
                         depth: float, water_density: float = 1000.0, g: float = 9.81,
                         n_modes: int = 80) -> PontoonCoefficients:
    """Radiation coefficients of a pontoon of length L, width B, height h at ``omega``."""
    sol = solve_strip(omega, length, draft_of(height, density, water_density), depth,
                      n_modes=n_modes, water_density=water_density, g=g)
    return convert(sol, width, height)


def coefficient_table(omegas: np.ndarray, length: float, width: float, height: float,
                      density: float, depth: float, water_density: float = 1000.0,
                      g: float = 9.81, n_modes: int = 80) -> dict[str, np.ndarray]:
    """Coefficients over a frequency array; keys are the :class:`PontoonCoefficients` fields."""
    rows = [pontoon_coefficients(float(w), length, width, height, density, depth, water_density,
                                 g, n_modes) for w in np.atleast_1d(omegas)]
    keys = ("omega", "m_f_heave", "c_d_heave", "m_f_pitch_centre", "c_d_pitch_centre",
            "m_f_pitch_hinge", "c_d_pitch_hinge")
    return {k: np.array([getattr(r, k) for r in rows]) for k in keys}
