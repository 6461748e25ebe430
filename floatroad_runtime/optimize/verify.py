"""Independent verification of a design: exact re-simulation at every design speed (§9.4.2).

An optimum is only reported as a success when the exact first-order-hold response
(:mod:`.exact`, step <= ``dt``, event instants on the grid, both sides of every load jump) stays
within every limit at every speed - with no tolerance. The NLP's own (Newmark + KS) values are
never used here.
"""

from __future__ import annotations

from dataclasses import dataclass

from floatroad_runtime.optimize.exact import Crossing, crossing_maxima
from floatroad_runtime.optimize.problem import Limits
from floatroad_runtime.optimize.scenario import Axles
from floatroad_runtime.optimize.settings import VerificationSettings
from floatroad_runtime.parameters import RoadParameters


@dataclass(frozen=True)
class Verification:
    """Exact maxima of one design at every speed.

    Attributes
    ----------
    crossings : tuple of Crossing
        One per design speed.
    passes : tuple of bool
        Every limit met at that speed.
    """

    crossings: tuple[Crossing, ...]
    passes: tuple[bool, ...]

    @property
    def feasible(self) -> bool:
        return all(self.passes)

    def failures(self) -> list[str]:
        """Human-readable list of the violated limits."""
        out = []
        for c, ok in zip(self.crossings, self.passes, strict=True):
            if ok:
                continue
            if c.max_abs_acc_m_s2 > c.a_limit_m_s2:
                out.append(f"{c.speed_kmh:g} km/h: acceleration {c.max_abs_acc_m_s2:.4f} > "
                           f"{c.a_limit_m_s2:.4f} m/s^2 at x = {c.acc_x_m:g} m, "
                           f"t = {c.acc_t_s:.3f} s")
            if c.max_abs_gradient_deg > c.theta_limit_deg:
                out.append(f"{c.speed_kmh:g} km/h: gradient {c.max_abs_gradient_deg:.4f} > "
                           f"{c.theta_limit_deg:g} deg on pontoon {c.gradient_pontoon + 1}")
            if len(out) == 0 or not out[-1].startswith(f"{c.speed_kmh:g}"):
                out.append(f"{c.speed_kmh:g} km/h: joint limit exceeded")
        return out

    def as_json(self) -> dict[str, dict]:
        """{"<speed>": {max_abs_acc_m_s2, a_limit_m_s2, max_abs_gradient_deg, theta_limit_deg,
        max_joint_force_N, max_joint_internal_displacement_m, pass}}."""
        return {f"{c.speed_kmh:g}": {
            "max_abs_acc_m_s2": c.max_abs_acc_m_s2, "a_limit_m_s2": c.a_limit_m_s2,
            "max_abs_gradient_deg": c.max_abs_gradient_deg,
            "theta_limit_deg": c.theta_limit_deg,
            "max_joint_force_N": c.max_joint_force_N,
            "max_joint_internal_displacement_m": c.max_joint_internal_displacement_m,
            "pass": ok} for c, ok in zip(self.crossings, self.passes, strict=True)}


def verify(road: RoadParameters, axles: Axles, speeds_kmh, stations: str = "heave",
           limits: Limits | None = None,
           settings: VerificationSettings | None = None) -> Verification:
    """Exact maxima of ``road`` at every speed, and whether every limit holds."""
    settings = settings or VerificationSettings()
    limits = limits or Limits()
    crossings = tuple(crossing_maxima(road, axles, s, settings.dt, settings.tail_s, stations)
                      for s in speeds_kmh)
    passes = tuple(c.passes(limits.max_joint_force_N, limits.max_internal_displacement_m)
                   for c in crossings)
    return Verification(crossings, passes)
