"""CasADi IDAS integration of the road's DAE, from load event to load event (thesis §6.1).

Residual handed to IDAS (index 1, a = y'' algebraic)::

    x = [y, v, tau],  x' = T [v, a, 1],  0 = M a + C v + K y - (F0 + tau F1)

with scaled time s (t = t_start + T s). Between two events the load is F0 + tau F1 with tau the
time since the interval start, carried as a state (no explicit time inside the integrator). One
integrator with outputs at s = 1..m serves every run of m uniform grid steps (T = dt) and, with
m = 1, the partial steps to and from an event (T = the partial length); they are cached by m.
"""

from __future__ import annotations

from functools import lru_cache

import casadi as ca
import numpy as np
import scipy.sparse as sps

from floatroad_runtime.loads import LoadEvaluator
from floatroad_runtime.model import Model


class _Integrators:
    def __init__(self, model: Model, reltol: float, abstol: float, options: dict) -> None:
        n = model.n_dofs
        nx = model.n_radiation_states
        M_inf = model.mass_with_radiation()
        C_all = model.damping_with_radiation()
        M, C, K = (ca.DM(ca.Sparsity.triplet(n, n, m.tocoo().row.tolist(),
                                             m.tocoo().col.tolist()), m.tocoo().data.tolist())
                   for m in (sps.csr_matrix(M_inf), sps.csr_matrix(C_all), model.K))
        y, v, a = ca.SX.sym("y", n), ca.SX.sym("v", n), ca.SX.sym("a", n)
        xr = ca.SX.sym("x_r", nx)
        tau, T = ca.SX.sym("tau"), ca.SX.sym("T")
        F0, F1 = ca.SX.sym("F0", n), ca.SX.sym("F1", n)
        alg = ca.mtimes(M, a) + ca.mtimes(C, v) + ca.mtimes(K, y) - F0 - tau * F1
        ode = [v, a]
        rad = model.radiation
        if rad is not None:  # Cummins memory states: x_r' = A_r x_r + B_r v, force C_r x_r
            alg += ca.mtimes(ca.DM(np.asarray(rad.c_r)), xr)
            ode.append(ca.mtimes(ca.DM(np.asarray(rad.a_r)), xr)
                       + ca.mtimes(ca.DM(np.asarray(rad.b_r)), v))
        self.dae = {"x": ca.vertcat(y, v, xr, tau), "z": a, "p": ca.vertcat(F0, F1, T),
                    "ode": T * ca.vertcat(*ode, 1), "alg": alg}
        # z0 = M^-1 (F - C v - K y) is passed consistent; IDAS' own initial-condition solve
        # (calc_ic) then converges at once and also sets the state derivatives
        self.opts = {"reltol": reltol, "abstol": abstol, "calc_ic": True, **options}
        self.n, self.nx = n, nx
        self.model = model
        self.get = lru_cache(maxsize=None)(self._build)

    def consistent_acceleration(self, x: np.ndarray, force: np.ndarray) -> np.ndarray:
        from floatroad_runtime.simulate import _accelerations
        n = self.n
        return _accelerations(self.model, force[None, :], x[None, :n], x[None, n:2 * n],
                              x[None, 2 * n:])[0]

    def _build(self, m: int) -> ca.Function:
        return ca.integrator(f"road_{m}", "idas", self.dae, 0.0, np.arange(1.0, m + 1.0),
                             self.opts)


def integrate_idas(model: Model, loads: LoadEvaluator, t: np.ndarray, events: np.ndarray,
                   settings) -> tuple:
    """States on the grid ``t`` and at the ``events`` (see :func:`simulate.simulate`)."""
    ints = _Integrators(model, settings.reltol, settings.abstol, settings.options)
    n = ints.n
    dt = t[1] - t[0]
    bounds = np.concatenate(([t[0]], events, [t[-1]]))
    ns = 2 * n + ints.nx
    X = np.zeros((t.size, ns))
    EX = np.zeros((events.size, ns))
    x = np.zeros(ns)
    z = np.zeros(n)
    calls = 0

    for k in range(bounds.size - 1):
        a, b = bounds[k], bounds[k + 1]
        (f0,), (slope,) = loads.linear_pieces(a, b)
        first = int(np.searchsorted(t, a, side="right"))      # first grid point > a
        last = int(np.searchsorted(t, b, side="right")) - 1   # last grid point <= b
        tau = 0.0
        if last >= first:
            g1 = t[first]
            xs, z = _advance_from(ints, x, z, 0.0, g1 - a, 1, f0, slope, n)
            calls += 1
            x = xs[-1]
            X[first] = x
            tau = g1 - a
            m = last - first
            if m:
                xs, z = _advance_from(ints, x, z, tau, dt, m, f0, slope, n)
                calls += 1
                X[first + 1: last + 1] = xs
                x = xs[-1]
                tau += m * dt
            if t[last] < b:
                x, z = _advance_from(ints, x, z, tau, b - t[last], 1, f0, slope, n)
                x = x[-1]
                calls += 1
        else:
            xs, z = _advance_from(ints, x, z, 0.0, b - a, 1, f0, slope, n)
            calls += 1
            x = xs[-1]
        if k < events.size:
            EX[k] = x
    return X, EX, {"integrator_calls": calls, "integrators_built": ints.get.cache_info().currsize}


def _advance_from(ints, x, z, tau, T, m, f0, slope, n):
    """Integrate m scaled steps of length T from time-in-interval tau; states after each."""
    z = ints.consistent_acceleration(x, f0 + tau * slope)
    res = ints.get(m)(x0=np.concatenate([x, [tau]]), z0=z,
                      p=np.concatenate([f0, slope, [T]]))
    xf = np.array(res["xf"])
    return xf[:-1].T, np.array(res["zf"])[:, -1]
