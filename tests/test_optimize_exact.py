"""The exact first-order-hold propagator used for verification, and the NLP's transcription,
against an independent adaptive integration of the same equations (thesis eq 6.1 / 9.10)."""

from __future__ import annotations

import casadi as ca
import numpy as np
from scipy.integrate import solve_ivp

from floatroad_runtime.model import Model
from floatroad_runtime.optimize.design import DesignSpace, length_groups
from floatroad_runtime.optimize.exact import (
    crossing_maxima,
    deck_stations,
    event_times,
    simulate_crossing,
)
from floatroad_runtime.optimize.scenario import DESIGN_AXLES, a_limit, schedule, theta_limit_deg
from floatroad_runtime.optimize.settings import TranscriptionSettings
from floatroad_runtime.optimize.transcription import Transcription
from tests._roads import small_road

SPEED = 80.0


def test_comfort_limits_eq_9_1():
    assert np.isclose(a_limit(80.0), 0.981)
    assert np.isclose(a_limit(120.0), (80 / 120) ** 2 * 0.981)
    assert theta_limit_deg(80.0) == 1.8 and theta_limit_deg(100.0) == 1.35


def test_event_order_alternates_front_and_rear_axle():
    s = schedule(np.array([4.5, 5.5, 4.5, 5.5, 4.5]), DESIGN_AXLES)
    assert s.events[:4] == [(0, 0), (1, 0), (0, 1), (1, 1)]
    assert s.pontoon[0].tolist() == [0, -1] and s.pontoon[-1].tolist() == [-1, 4]


def test_exact_propagator_matches_adaptive_integration():
    """Same load model, independent integrator: scipy RK45 at rtol 1e-10 between events."""
    road = small_road()
    res = simulate_crossing(road, DESIGN_AXLES, SPEED, dt=2e-3, tail_s=0.5)
    model = Model(road)
    M, C, K = model.dense()
    Minv = np.linalg.inv(M)
    v = SPEED / 3.6
    offsets, loads = np.array(DESIGN_AXLES.offsets_m), np.array(DESIGN_AXLES.loads_N)
    n = road.n_dofs
    events = event_times(road, DESIGN_AXLES, v)
    events = np.append(events, events[-1] + 0.5)
    z = np.zeros(2 * n)
    for t0, t1 in zip(events[:-1], events[1:], strict=True):
        mid = 0.5 * (t0 + t1)
        idx_b = model.load_matrix(v * mid - offsets)   # axle assignment of this interval

        def rhs(t, z, idx_b=idx_b, mid=mid):
            # b(x) is affine in x on a fixed pontoon: shift the mid-interval rows by the
            # derivative db/dx, taken from two nearby points on the same pontoon
            x, xm = v * t - offsets, v * mid - offsets
            db = (model.load_matrix(xm + 1e-3) - model.load_matrix(xm - 1e-3)) / 2e-3
            F = np.asarray((idx_b + db.multiply((x - xm)[:, None])).T @ loads).ravel()
            y, yd = z[:n], z[n:]
            return np.concatenate([yd, Minv @ (F - C @ yd - K @ y)])
        sol = solve_ivp(rhs, (t0, t1), z, rtol=1e-10, atol=1e-13, dense_output=True)
        z = sol.y[:, -1]
        sel = (res["t"] >= t0) & (res["t"] <= t1)
        ref = sol.sol(res["t"][sel])
        np.testing.assert_allclose(res["y"][sel], ref[:n].T, rtol=0,
                                   atol=1e-7 * np.abs(res["y"]).max())


def test_transcription_tracks_the_exact_response():
    """Newmark with 8 substeps per event interval vs the exact propagator: the maxima that the
    NLP constrains agree to 1 % on a small road (the margin of TranscriptionSettings is 2 %)."""
    road = small_road()
    space = DesignSpace(road, length_groups("symmetric", 5), ("c_cl", "c_int"))
    tr = Transcription(space, DESIGN_AXLES, (SPEED,), TranscriptionSettings(tail_s=2.0),
                       space.initial())
    cr = tr.crossings[0]
    f = ca.Function("f", [tr.p], [ca.mmax(ca.fabs(cr.acc)), ca.mmax(ca.fabs(cr.theta))])
    acc_n, th_n = (float(v) for v in f(space.initial()))
    exact = crossing_maxima(road, DESIGN_AXLES, SPEED, dt=1e-3, tail_s=2.0)
    assert abs(acc_n * exact.a_limit_m_s2 / exact.max_abs_acc_m_s2 - 1) < 0.01
    assert abs(th_n * exact.theta_limit_deg / exact.max_abs_gradient_deg - 1) < 0.01


def test_stations_measure_heave_at_centres():
    road = small_road()
    E, xs = deck_stations(road, "heave")
    assert E.shape == (3, road.n_dofs)
    np.testing.assert_allclose(xs, road.pontoon_starts[1:-1] + road.lengths[1:-1] / 2)
    np.testing.assert_array_equal(E[0, :3], [0.0, 1.0, 0.0])
