"""Element matrices by the displacement method (thesis App. II, eqs II.1-II.3, 5.7-5.13).

Independent of the energy route in :mod:`derive.lagrange`: each generalized coordinate in turn is
given a unit displacement (or velocity) with all others held at zero; the forces of springs,
dashpots and the Winkler foundation on each pontoon are computed and resolved into a vertical
force on the reference point and a moment about it (Newton-Euler, II.1). Column j of K (C) is
minus those generalized forces. Inertia comes from the textbook box formula J_c = m (L^2+h^2)/12
moved to the hinge by the parallel-axis theorem.
"""

from __future__ import annotations

import sympy as sp

from derive import symbols as s
from derive.kinematics import PontoonCoordinates, pontoon_coordinates
from derive.schematizations import JointElement, Schematization


def _resolve(pc: PontoonCoordinates, length: sp.Expr, force: sp.Expr, at_xi: sp.Expr
             ) -> list[sp.Expr]:
    """Generalized forces (vertical force, moment about the reference) of a downward force."""
    moment = force * (at_xi - pc.reference(length))
    return [force, moment] if pc.kind == "mid" else [moment]


def _unit_states(dofs: tuple[sp.Symbol, ...]) -> list[dict[sp.Symbol, int]]:
    return [{q: int(i == j) for i, q in enumerate(dofs)} for j in range(len(dofs))]


def _joint_generalized_forces(element: JointElement, left: PontoonCoordinates,
                              right: PontoonCoordinates, state: dict) -> list[sp.Expr]:
    """Forces of one element on the two pontoons for a given (unit) state of the coordinates."""
    coeff = s.joint_parameter(element.parameter)
    th_l, th_r = left.theta.subs(state), right.theta.subs(state)
    if element.measure == "vertical":
        u_l = left.displacement(s.L_l, s.L_l).subs(state)
        u_r = right.displacement(s.L_r, 0).subs(state)
        f = coeff * (u_l - u_r)   # tension-positive force pulling the left end up, the right down
        return _resolve(left, s.L_l, -f, s.L_l) + _resolve(right, s.L_r, f, 0)
    if element.measure == "rotation":
        moment = coeff * (th_r - th_l)   # restoring couple: drives theta_l up, theta_r down
        forces_l = [0, moment] if left.kind == "mid" else [moment]
        forces_r = [0, -moment] if right.kind == "mid" else [-moment]
        return forces_l + forces_r
    z = s.height_expression(element.height)
    f_h = coeff * z * (th_l - th_r)       # horizontal force at height z, pushing the left end back
    # a horizontal force +F at height z gives a moment +F z in the theta sense (kinematics.py)
    forces_l = [0, -f_h * z] if left.kind == "mid" else [-f_h * z]
    forces_r = [0, f_h * z] if right.kind == "mid" else [f_h * z]
    return forces_l + forces_r


def joint_element(schematization: Schematization, left_kind: str, right_kind: str
                  ) -> dict[str, sp.Matrix]:
    """C and K of one joint on [dofs_left, dofs_right] by unit displacements."""
    left = pontoon_coordinates(left_kind, "l_")
    right = pontoon_coordinates(right_kind, "r_")
    dofs = left.dofs + right.dofs
    n = len(dofs)
    K = sp.zeros(n, n)
    C = sp.zeros(n, n)
    for j, state in enumerate(_unit_states(dofs)):
        for element in schematization.elements:
            forces = _joint_generalized_forces(element, left, right, state)
            target = K if element.kind == "spring" else C
            for i in range(n):
                target[i, j] -= forces[i]
    return {"damping": sp.expand(C), "stiffness": sp.expand(K)}


def pontoon_element(kind: str) -> dict[str, sp.Matrix]:
    """M, C, K and load vector of one pontoon by Newton-Euler equilibrium (II.1)."""
    pc = pontoon_coordinates(kind)
    n = len(pc.dofs)
    L = s.L
    mass = s.rho0 * s.B * s.h * L
    j_centre = mass * (L**2 + s.h**2) / 12
    fluid_heave = s.mf_w * s.B * L
    fluid_pitch_centre = s.mf_t * s.B * L * (L**2 + s.h**2) / 12
    offset = 0 if kind == "mid" else L / 2       # parallel-axis distance centre -> hinge
    j_ref = j_centre + mass * offset**2 + fluid_pitch_centre + s.mf_t * s.B * L * offset**2
    M = sp.diag(mass + fluid_heave, j_ref) if kind == "mid" else sp.Matrix([[j_ref]])
    C = sp.diag(s.cd_w * L, s.cd_t * L) if kind == "mid" else sp.Matrix([[s.cd_t * L]])
    K = sp.zeros(n, n)
    x = sp.Symbol("x", real=True)
    for j, state in enumerate(_unit_states(pc.dofs)):
        pressure = -s.kd * pc.displacement(L, x).subs(state)    # Winkler force per metre
        for i, g in enumerate(_resolve(pc, L, pressure, x)):
            K[i, j] = -sp.integrate(g, (x, 0, L))
    b = sp.Matrix(_resolve(pc, L, sp.Integer(1), s.xi))
    return {"mass": sp.expand(M), "damping": C, "stiffness": sp.expand(K), "load": b}
