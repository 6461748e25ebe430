"""Consistency checks of the BEM coefficients: Haskind relation, 2D strip limit, coupling size.

* Haskind / Newman (Newman 1977, Marine Hydrodynamics §6.18): the damping of a single body follows
  from its wave-excitation forces X_j(beta) per unit wave amplitude,
  ``B_jj = k / (8 pi rho g c_g) int_0^{2 pi} |X_j(beta)|^2 d beta`` with the group velocity
  ``c_g = omega / (2 k) (1 + 2 k H / sinh 2 k H)`` (``omega / (2 k)`` in deep water).
* Strip limit: the per-metre coefficients of boxes of widths B and 4 B are extrapolated linearly in
  1/B to the 2D strip (1/B -> 0); the strip theory of the thesis should hold where the 5.4 m
  pontoon is already close to that limit.
* Coupling: coupled reduced matrices vs those of the same pontoons solved in isolation.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.optimize import brentq

from floatroad_runtime.hydro.bem.geometry import RoadGeometry
from floatroad_runtime.hydro.bem.kinematics import kinematic_map, reduce_matrix
from floatroad_runtime.hydro.bem.mesh import MeshSettings
from floatroad_runtime.hydro.bem.solve import excitation_sweep, radiation_sweep


def wavenumber(omega: float, depth: float, g: float = 9.81) -> float:
    """Root of omega^2 = g k tanh(k H)."""
    k_deep = omega**2 / g
    if np.isinf(depth):
        return k_deep
    return brentq(lambda k: g * k * np.tanh(k * depth) - omega**2, 1e-12,
                  k_deep / np.tanh(min(k_deep * depth, 50.0)) * 1.5 + 1e-9)


def group_velocity(omega: float, depth: float, g: float = 9.81) -> float:
    k = wavenumber(omega, depth, g)
    if np.isinf(depth) or k * depth > 50.0:
        return omega / (2 * k)
    return omega / (2 * k) * (1 + 2 * k * depth / np.sinh(2 * k * depth))


def haskind_check(geometry: RoadGeometry, omegas, settings: MeshSettings | None = None,
                  n_headings: int = 16, rho: float = 1000.0, g: float = 9.81) -> dict:
    """Radiation damping vs damping from excitation forces, single body, diagonal entries.

    Returns
    -------
    dict
        ``omegas``, ``radiation`` and ``haskind`` (K, 2N) arrays in BEM DOFs.
    """
    omegas = np.asarray(omegas, dtype=float)
    headings = 2 * np.pi * np.arange(n_headings) / n_headings   # periodic trapezoid rule
    sweep = radiation_sweep(geometry, omegas, settings, rho=rho, g=g, cache_dir=None,
                            progress=False)
    x = excitation_sweep(geometry, omegas, headings, settings, rho=rho, g=g)
    integral = (np.abs(x) ** 2).mean(axis=1) * 2 * np.pi
    factor = np.array([wavenumber(w, geometry.depth, g)
                       / (8 * np.pi * rho * g * group_velocity(w, geometry.depth, g))
                       for w in omegas])
    return {"omegas": omegas, "radiation": np.diagonal(sweep.damping, axis1=1, axis2=2),
            "haskind": factor[:, None] * integral}


def strip_check(length: float, width: float, draft: float, depth: float, omegas,
                settings: MeshSettings | None = None, rho: float = 1000.0,
                g: float = 9.81) -> dict:
    """Per-metre heave/pitch coefficients of one pontoon of width B and 4B, and the 2D limit.

    Returns
    -------
    dict
        ``per_metre_B``, ``per_metre_4B`` and ``strip_2d`` with keys ``added_mass``/``damping``,
        each (K, 2) [heave, pitch] about the centre, per metre of width.
    """
    out = {}
    for label, b in (("per_metre_B", width), ("per_metre_4B", 4 * width)):
        geometry = RoadGeometry((length,), b, draft, depth)
        sweep = radiation_sweep(geometry, omegas, settings, rho=rho, g=g, cache_dir=None,
                                progress=False)
        out[label] = {"added_mass": np.diagonal(sweep.added_mass, axis1=1, axis2=2) / b,
                      "damping": np.diagonal(sweep.damping, axis1=1, axis2=2) / b}
    # c(B) = c_2D + e / B  ->  c_2D = (4 c(4B) - c(B)) / 3
    out["strip_2d"] = {k: (4 * out["per_metre_4B"][k] - out["per_metre_B"][k]) / 3
                       for k in ("added_mass", "damping")}
    out["omegas"] = np.asarray(omegas, dtype=float)
    return out


def isolated_matrices(geometry: RoadGeometry, omegas, settings: MeshSettings | None = None,
                      rho: float = 1000.0, g: float = 9.81, cache_dir=None):
    """Block-diagonal (2N, 2N) A and B of every pontoon solved alone (same mesh rules)."""
    n = geometry.n_pontoons
    a = np.zeros((len(omegas), 2 * n, 2 * n))
    b = np.zeros_like(a)
    solved: dict[float, tuple[np.ndarray, np.ndarray]] = {}
    for i, length in enumerate(geometry.lengths):
        if length not in solved:
            single = replace(geometry, lengths=(length,), gap=0.0)
            sweep = radiation_sweep(single, omegas, settings, rho=rho, g=g, cache_dir=cache_dir,
                                    progress=False)
            solved[length] = (sweep.added_mass, sweep.damping)
        a[:, 2 * i:2 * i + 2, 2 * i:2 * i + 2] = solved[length][0]
        b[:, 2 * i:2 * i + 2, 2 * i:2 * i + 2] = solved[length][1]
    return a, b


def coupling_size(coupled: np.ndarray, isolated: np.ndarray, lengths) -> dict:
    """How much coupling changes the reduced matrices (model DOFs), per frequency.

    Returns
    -------
    dict
        ``diag_change`` (K, n): coupled/isolated - 1 of each diagonal entry;
        ``offdiag_fraction`` (K,): ||coupled - its isolated-pattern part||_F / ||coupled||_F,
        where the isolated pattern is the 2x2 (1x1 for end) block of each pontoon.
    """
    t = kinematic_map(lengths)
    c = reduce_matrix(coupled, t)
    s = reduce_matrix(isolated, t)
    diag_change = np.diagonal(c, axis1=1, axis2=2) / np.diagonal(s, axis1=1, axis2=2) - 1.0
    pattern = reduce_matrix(isolated != 0.0, t) != 0.0
    off = np.where(pattern, 0.0, c)
    return {"diag_change": diag_change,
            "offdiag_fraction": np.linalg.norm(off, axis=(1, 2)) / np.linalg.norm(c, axis=(1, 2))}
