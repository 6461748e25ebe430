"""The default case function of a sweep: one road, one scenario -> the comfort quantities.

A case function maps a case dictionary (:meth:`floatroad_runtime.sweep_spec.SweepSpec.case`) to
a dictionary of floats with the keys of :data:`OUTPUTS`. It must be a module-level function so
that it can be sent to worker processes and Dask workers.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from floatroad_runtime.config import parse_config
from floatroad_runtime.optimize.exact import crossing_maxima
from floatroad_runtime.optimize.scenario import DESIGN_AXLES, Axles

#: output name -> (units, description)
OUTPUTS = {
    "max_abs_acc_m_s2": ("m/s^2", "maximum vertical deck acceleration at the stations"),
    "max_abs_gradient_deg": ("deg", "maximum pontoon rotation (deck gradient)"),
    "max_joint_force_N": ("N", "maximum joint force k Delta + c Delta' (eqs 9.12-9.15)"),
    "max_joint_internal_displacement_m": ("m", "maximum relative displacement across a joint"),
    "a_limit_m_s2": ("m/s^2", "acceleration limit a_max(c) = (80/c)^2 0.1 g (eq 9.1)"),
    "theta_limit_deg": ("deg", "gradient limit: 1.8 deg <= 80 km/h, else 1.35 deg"),
    "comfort_pass": ("1", "1 when both comfort limits hold, else 0 (eq 9.9)"),
}


def platoon(axles: Axles, spacing_m: float, n_vehicles: int) -> Axles:
    """``n_vehicles`` copies of a vehicle, front axles ``spacing_m`` apart (thesis §9.4.3)."""
    loads, offsets = [], []
    for k in range(n_vehicles):
        loads += list(axles.loads_N)
        offsets += [k * spacing_m + d for d in axles.offsets_m]
    return Axles(tuple(loads), tuple(offsets), f"{n_vehicles} x {axles.name} at {spacing_m} m")


def comfort_case(case: Mapping[str, Any]) -> dict[str, float]:
    """Exact response of one case (:func:`floatroad_runtime.optimize.exact.crossing_maxima`)."""
    road = parse_config(case["config"]).road
    sc = case["scenario"]
    axles = DESIGN_AXLES
    if sc["kind"] == "platoon":
        axles = platoon(DESIGN_AXLES, float(sc["spacing_m"]), int(sc["n_vehicles"]))
    c = crossing_maxima(road, axles, float(sc["speed_kmh"]), float(sc["dt"]),
                        float(sc["tail_s"]), str(sc["stations"]))
    return {"max_abs_acc_m_s2": c.max_abs_acc_m_s2,
            "max_abs_gradient_deg": c.max_abs_gradient_deg,
            "max_joint_force_N": c.max_joint_force_N,
            "max_joint_internal_displacement_m": c.max_joint_internal_displacement_m,
            "a_limit_m_s2": c.a_limit_m_s2, "theta_limit_deg": c.theta_limit_deg,
            "comfort_pass": float(c.passes())}
