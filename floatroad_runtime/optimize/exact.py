"""Exact response of the road to one vehicle crossing it (independent verification, thesis §9.4).

Equation of motion (eq 6.1 / 9.10), n = 2N-2 DOFs, in first-order form z = [y; y']::

    M y'' + C y' + K y = F(t),    z' = A z + B F(t),
    A = [[0, I], [-M^-1 K, -M^-1 C]],  B = [[0], [M^-1]]

Between two load events F(t) is linear in t, so the solution over a step of length h is exact
(first-order hold): z(h) = Phi z(0) + G0 F(0) + G1 F'(0), with Phi = e^{Ah},
G0 = int e^{A(h-s)} B ds, G1 = int e^{A(h-s)} B s ds, read off one matrix exponential of an
augmented matrix. Every interval between events is cut into equal steps no longer than ``dt``;
the event instants are grid points and the accelerations are evaluated on both sides of each
(the load jumps there when the axle crosses a joint, and so does y'').

This module uses only :class:`floatroad_runtime.model.Model` (the NumPy assembly and
``load_matrix``) - none of the CasADi transcription of the NLP - so that it verifies the optimum
independently.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import scipy.linalg as sla

from floatroad_runtime.model import Model, pontoon_dofs, pontoon_kind
from floatroad_runtime.optimize.scenario import Axles, a_limit, theta_limit_deg
from floatroad_runtime.parameters import RoadParameters


@dataclass(frozen=True)
class Crossing:
    """Maxima of one vehicle crossing at one speed, and where they occur.

    Attributes
    ----------
    speed_kmh : float
    max_abs_acc_m_s2 : float
        max over time and over the stations (:data:`STATION_SETS`) of |u''(x_s, t)|.
    acc_x_m, acc_t_s : float
        Deck position and time of that maximum.
    max_abs_gradient_deg : float
        max over time and pontoons of |theta_i| [deg].
    gradient_pontoon : int
        Pontoon (0-based) where it occurs.
    max_joint_force_N : float
        max over time and joints of |k_j Delta_j + c_j Delta_j'| (eqs 9.12-9.15).
    max_joint_internal_displacement_m : float
        max over time and joints of |Delta_j|, the relative vertical displacement across joint j.
    a_limit_m_s2, theta_limit_deg : float
        Comfort limits at this speed (eq 9.1, §9.1).
    n_points : int
        Time points evaluated (event instants counted twice).
    """

    speed_kmh: float
    max_abs_acc_m_s2: float
    acc_x_m: float
    acc_t_s: float
    max_abs_gradient_deg: float
    gradient_pontoon: int
    max_joint_force_N: float
    max_joint_internal_displacement_m: float
    a_limit_m_s2: float
    theta_limit_deg: float
    n_points: int

    def passes(self, max_joint_force_N: float | None = None,
               max_internal_displacement_m: float | None = None) -> bool:
        """True when every maximum is within its limit (no tolerance)."""
        ok = (self.max_abs_acc_m_s2 <= self.a_limit_m_s2
              and self.max_abs_gradient_deg <= self.theta_limit_deg)
        if max_joint_force_N is not None:
            ok = ok and self.max_joint_force_N <= max_joint_force_N
        if max_internal_displacement_m is not None:
            ok = ok and self.max_joint_internal_displacement_m <= max_internal_displacement_m
        return bool(ok)

    def as_dict(self) -> dict:
        return asdict(self)


#: where the deck acceleration is measured: "heave" = the centre of gravity of every
#: intermediate pontoon, w_i'' - the thesis' a_c ("a_c appears on even entries in the
#: acceleration vector", §9.4.1 after eq 9.11); "centres" = the centre of every pontoon, the two
#: end pontoons included (theta'' L/2 there); "ends" = both ends of every pontoon, i.e. the
#: maximum over the whole deck, since u'' is linear along a rigid pontoon.
STATION_SETS = ("heave", "centres", "ends")


def station_points(road: RoadParameters, where: str = "heave") -> list[tuple[int, float]]:
    """(pontoon, local xi) of the acceleration stations of :data:`STATION_SETS` ``where``."""
    n = road.n_pontoons
    if where == "heave":
        return [(i, 0.5 * float(road.lengths[i])) for i in range(1, n - 1)]
    if where == "centres":
        return [(i, 0.5 * float(road.lengths[i])) for i in range(n)]
    if where == "ends":
        return [(i, xi) for i in range(n) for xi in (0.0, float(road.lengths[i]))
                if not ((i == 0 and xi == 0.0) or (i == n - 1 and xi > 0.0))]
    raise ValueError(f"stations must be one of {STATION_SETS}, not {where!r}")


def deck_stations(road: RoadParameters, where: str = "heave") -> tuple[np.ndarray, np.ndarray]:
    """Station matrix E (n_stations x n_dofs) with u(x_s) = E y, and the positions x_s [m].

    Uses the generated NumPy load functions b(xi) of each pontoon (u = b . y, III.59-III.65).
    """
    model = Model(road)
    n = road.n_pontoons
    dofs = pontoon_dofs(n)
    rows, xs = [], []
    starts = road.pontoon_starts
    for i, xi in station_points(road, where):
        fn = getattr(model.gen, f"pontoon_{pontoon_kind(i, n)}_load")
        row = np.zeros(road.n_dofs)
        row[dofs[i]] = np.asarray(fn(road.lengths[i], xi), dtype=float)[..., 0].ravel()
        rows.append(row)
        xs.append(starts[i] + xi)
    return np.array(rows), np.array(xs)


def theta_indices(n_pontoons: int) -> np.ndarray:
    """DOF index of theta_i for every pontoon."""
    return np.array([d[-1] for d in pontoon_dofs(n_pontoons)])


def event_times(road: RoadParameters, axles: Axles, speed_m_s: float) -> np.ndarray:
    """Sorted distinct times at which an axle crosses a pontoon boundary [s]."""
    bounds = np.concatenate(([0.0], np.cumsum(road.lengths)))
    t = np.sort(np.add.outer(np.asarray(axles.offsets_m), bounds).ravel()) / speed_m_s
    return t[np.concatenate(([True], np.diff(t) > 1e-12))]


def _foh(A: np.ndarray, B: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Phi, G0, G1 of a first-order-hold step h (one expm of the augmented matrix)."""
    n, m = B.shape
    aug = np.zeros((n + 2 * m, n + 2 * m))
    aug[:n, :n] = A * h
    aug[:n, n:n + m] = B * h
    aug[n:n + m, n + m:] = np.eye(m) * h
    E = sla.expm(aug)
    # state [z; u; u'] with u(s) = u0 + u' s: the blocks are Phi, G0 and G1
    return E[:n, :n], E[:n, n:n + m], E[:n, n + m:]


def simulate_crossing(road: RoadParameters, axles: Axles, speed_kmh: float, dt: float = 1e-3,
                      tail_s: float = 2.0) -> dict[str, np.ndarray]:
    """Exact response on a grid no coarser than ``dt`` from t = 0 (front axle at x = 0, road at
    rest) until ``tail_s`` after the rear axle has left the road.

    Returns
    -------
    dict with ``t`` (n_t,), ``y``, ``v``, ``a`` (n_t, n_dofs): displacement, velocity and
    acceleration; an event instant appears twice (before and after the load jump).
    """
    model = Model(road)
    M, C, K = model.dense()
    n = road.n_dofs
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    B = np.vstack([np.zeros((n, n)), Minv])
    v = speed_kmh / 3.6
    events = event_times(road, axles, v)
    events = np.append(events, events[-1] + tail_s)
    loads = np.asarray(axles.loads_N)
    offsets = np.asarray(axles.offsets_m)

    def force(t: float) -> np.ndarray:
        return np.asarray(model.load_matrix(v * t - offsets).T @ loads).ravel()

    z = np.zeros(2 * n)
    ts, ys, vs, acc = [], [], [], []
    for t0, t1 in zip(events[:-1], events[1:], strict=True):
        h_int = t1 - t0
        # the load is linear inside the interval: sample it at two interior points
        f1, f2 = force(t0 + h_int / 3), force(t0 + 2 * h_int / 3)
        slope = (f2 - f1) * 3 / h_int
        f_start = f1 - slope * h_int / 3
        m = max(1, int(np.ceil(h_int / dt - 1e-9)))
        h = h_int / m
        Phi, G0, G1 = _foh(A, B, h)
        zs = np.empty((m + 1, 2 * n))
        zs[0] = z
        for j in range(m):
            zs[j + 1] = Phi @ zs[j] + G0 @ (f_start + slope * h * j) + G1 @ slope
        z = zs[-1]
        tt = t0 + h * np.arange(m + 1)
        F = f_start[None, :] + slope[None, :] * (tt - t0)[:, None]
        a = (F - zs[:, n:] @ C.T - zs[:, :n] @ K.T) @ Minv.T
        ts.append(tt)
        ys.append(zs[:, :n])
        vs.append(zs[:, n:])
        acc.append(a)
    return {"t": np.concatenate(ts), "y": np.concatenate(ys), "v": np.concatenate(vs),
            "a": np.concatenate(acc)}


def crossing_maxima(road: RoadParameters, axles: Axles, speed_kmh: float, dt: float = 1e-3,
                    tail_s: float = 2.0, stations: str = "heave") -> Crossing:
    """:class:`Crossing` maxima of :func:`simulate_crossing` (thesis §9.4.2, eqs 9.9, 9.12-9.15);
    ``stations`` as in :data:`STATION_SETS`."""
    res = simulate_crossing(road, axles, speed_kmh, dt, tail_s)
    E, xs = deck_stations(road, stations)
    acc = np.abs(res["a"] @ E.T)
    k_acc = np.unravel_index(int(np.argmax(acc)), acc.shape)
    theta = np.degrees(np.abs(res["y"][:, theta_indices(road.n_pontoons)]))
    k_th = np.unravel_index(int(np.argmax(theta)), theta.shape)
    model = Model(road)
    D = model.joint_measures()
    kinds = {e[2]: e[0] for e in model.gen.JOINT_ELEMENTS}
    spring = next(p for p, kind in kinds.items() if kind == "spring")
    rel = res["y"] @ D[spring].T.toarray()
    force = np.zeros_like(rel)
    for p, Dp in D.items():
        kin = res["y"] if kinds[p] == "spring" else res["v"]
        force += road.joints[p][None, :] * (kin @ Dp.T.toarray())
    return Crossing(
        speed_kmh=float(speed_kmh), max_abs_acc_m_s2=float(acc[k_acc]),
        acc_x_m=float(xs[k_acc[1]]), acc_t_s=float(res["t"][k_acc[0]]),
        max_abs_gradient_deg=float(theta[k_th]), gradient_pontoon=int(k_th[1]),
        max_joint_force_N=float(np.abs(force).max()),
        max_joint_internal_displacement_m=float(np.abs(rel).max()),
        a_limit_m_s2=a_limit(speed_kmh, road.water.g), theta_limit_deg=theta_limit_deg(speed_kmh),
        n_points=int(res["t"].size))
