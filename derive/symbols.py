"""The symbols of the model, with their units; generated-function arguments carry these names."""

from __future__ import annotations

import sympy as sp

_POSITIVE = {"positive": True, "real": True}
_REAL = {"real": True}

# pontoon geometry and material
L = sp.Symbol("L", **_POSITIVE)          # pontoon length [m]
B = sp.Symbol("B", **_POSITIVE)          # pontoon (road) width [m]
h = sp.Symbol("h", **_POSITIVE)          # pontoon height [m]
rho0 = sp.Symbol("rho0", **_POSITIVE)    # pontoon density [kg/m^3]
# hydrodynamics (thesis App. V.1 units)
mf_w = sp.Symbol("mf_w", **_REAL)        # heave added mass [kg/m^2]
mf_t = sp.Symbol("mf_t", **_REAL)        # pitch ("equivalent") added mass [kg/m^2]
cd_w = sp.Symbol("cd_w", **_REAL)        # heave damping per metre length [Ns/m/m]
cd_t = sp.Symbol("cd_t", **_REAL)        # pitch damping per metre length [Nms/rad/m]
kd = sp.Symbol("kd", **_REAL)            # Winkler buoyancy rho g B [N/m/m]
# joint: lengths of the pontoons either side
L_l = sp.Symbol("L_l", **_POSITIVE)      # length of the pontoon left of the joint [m]
L_r = sp.Symbol("L_r", **_POSITIVE)      # length of the pontoon right of the joint [m]
# point load position on a pontoon, from its left end
xi = sp.Symbol("xi", **_REAL)            # [m]
t = sp.Symbol("t", **_REAL)              # time [s]

UNITS = {
    "L": "m", "B": "m", "h": "m", "rho0": "kg/m^3", "mf_w": "kg/m^2", "mf_t": "kg/m^2",
    "cd_w": "Ns/m/m", "cd_t": "Nms/rad/m", "kd": "N/m/m", "L_l": "m", "L_r": "m", "xi": "m",
}


def joint_parameter(name: str) -> sp.Symbol:
    """Symbol of a joint-element coefficient (stiffness or damping, non-negative by design)."""
    return sp.Symbol(name, real=True)


def height_expression(fraction_of_h: str) -> sp.Expr:
    """Height ``z`` of a joint element above the pontoon axis, given as a fraction of ``h``.

    ``"1/2"`` means deck level (z = h/2), ``"-1/2"`` the keel. Parsed by ``sympy.Rational`` (no
    code evaluation).
    """
    return sp.Rational(fraction_of_h) * h
