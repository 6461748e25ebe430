"""The catalogue of element functions that code generation emits for one schematization.

Every function is element-level (one pontoon, one joint), so the generated code is valid for any
number of pontoons; the runtime assembles the global matrices. Each entry carries its argument
order, local DOF names and the sympy matrix to emit; both derivations must agree on it.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import sympy as sp

from derive import lagrange
from derive import symbols as s
from derive.kinematics import JOINT_KINDS, PONTOON_KINDS, pontoon_coordinates
from derive.schematizations import Schematization

PONTOON_ARGUMENTS = {
    "mass": (s.L, s.B, s.h, s.rho0, s.mf_w, s.mf_t),
    "damping": (s.L, s.cd_w, s.cd_t),
    "stiffness": (s.L, s.kd),
    "load": (s.L, s.xi),
}


@dataclass(frozen=True)
class ElementFunction:
    """One generated function: ``name(*arguments) -> matrix`` on the listed local DOFs."""

    name: str
    summary: str
    arguments: tuple[sp.Symbol, ...]
    rows: tuple[str, ...]
    columns: tuple[str, ...]
    matrix: sp.Matrix

    def __post_init__(self) -> None:
        extra = self.matrix.free_symbols - set(self.arguments)
        if extra:
            raise ValueError(f"{self.name}: expression uses symbols not in its arguments: {extra}")


def dof_names(kind: str, prefix: str = "") -> tuple[str, ...]:
    return tuple(prefix + str(q) for q in pontoon_coordinates(kind).dofs)


def joint_arguments(schematization: Schematization, kind: str) -> tuple[sp.Symbol, ...]:
    params = tuple(s.joint_parameter(e.parameter) for e in schematization.elements
                   if e.kind == kind)
    return (s.L_l, s.L_r, s.h) + params


def joint_measures(schematization: Schematization, left_kind: str, right_kind: str) -> sp.Matrix:
    """Rows r_e such that delta_e = r_e . q for each element of the joint (q = [left, right])."""
    left = pontoon_coordinates(left_kind, "l_")
    right = pontoon_coordinates(right_kind, "r_")
    q = list(left.dofs + right.dofs)
    deltas = sp.Matrix([lagrange.joint_measure(e, left, right) for e in schematization.elements])
    return sp.expand(deltas.jacobian(q))


@cache
def element_functions(schematization: Schematization) -> tuple[ElementFunction, ...]:
    """All element functions of ``schematization`` derived by Lagrange's equations."""
    out: list[ElementFunction] = []
    for kind in PONTOON_KINDS:
        dofs = dof_names(kind)
        matrices = lagrange.pontoon_element(kind)
        for what in ("mass", "damping", "stiffness"):
            out.append(ElementFunction(
                f"pontoon_{kind}_{what}", f"{what} matrix of a {kind} pontoon",
                PONTOON_ARGUMENTS[what], dofs, dofs, matrices[what]))
        out.append(ElementFunction(
            f"pontoon_{kind}_load", f"generalized force of a unit downward load at xi on a "
            f"{kind} pontoon (column vector)", PONTOON_ARGUMENTS["load"], dofs, ("P",),
            matrices["load"]))
    for left_kind, right_kind in JOINT_KINDS:
        dofs = dof_names(left_kind, "l_") + dof_names(right_kind, "r_")
        matrices = lagrange.joint_element(schematization, left_kind, right_kind)
        tag = f"joint_{left_kind}_{right_kind}"
        for what, kind in (("stiffness", "spring"), ("damping", "dashpot")):
            out.append(ElementFunction(
                f"{tag}_{what}", f"{what} matrix of a joint between a {left_kind} and a "
                f"{right_kind} pontoon", joint_arguments(schematization, kind), dofs, dofs,
                matrices[what]))
        out.append(ElementFunction(
            f"{tag}_measures", "rows r_e with delta_e = r_e . q for the joint elements "
            f"({', '.join(e.parameter for e in schematization.elements)})",
            (s.L_l, s.L_r, s.h), tuple(e.parameter for e in schematization.elements), dofs,
            joint_measures(schematization, left_kind, right_kind)))
    return tuple(out)
