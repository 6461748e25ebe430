"""Frequency-dependent radiation in the time domain: Cummins equation, state-space kernel fit.

Cummins' equation for the structure with DOFs y (model units, n = 2N - 2),

    (M + A_inf) y'' + int_0^t K(t - tau) y'(tau) dtau + C y' + K_s y = F(t),

with the radiation (retardation) kernel and infinite-frequency added mass (Ogilvie 1964)

    K(t)  = (2/pi) int_0^inf B(omega) cos(omega t) domega,
    A(omega) = A_inf - (1/omega) int_0^inf K(t) sin(omega t) dt.

The convolution is replaced by a linear state-space system driven by the velocity,

    x' = A_r x + B_r y',    mu(t) = C_r x + D_r y'    (mu ~ int K y' dtau, D_r = 0),

so that ``K(t) ~ C_r exp(A_r t) B_r`` and ``C_r (i omega - A_r)^-1 B_r + D_r ~
B(omega) + i omega (A(omega) - A_inf)``. The realisation is found by the eigensystem realisation
algorithm (ERA, block Hankel SVD) of the sampled matrix kernel, its poles are made stable, C_r is
refitted by least squares, and passivity (Re G(i omega) positive semi-definite for all omega) is
checked on a dense grid and enforced by the smallest perturbation of C_r that removes the
violations. The order is the smallest that reaches the requested R^2 on the kernel and on
B(omega). A_inf follows from Ogilvie's relation with the fitted kernel, by least squares over the
BEM frequencies (the truncated BEM kernel itself does not decay, which spoils the direct
integral at low frequency).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from scipy.interpolate import PchipInterpolator

LOG = logging.getLogger(__name__)


@dataclass(frozen=True)
class FitSettings:
    """Settings of the kernel fit.

    Attributes
    ----------
    r2_target : float
        Smallest accepted coefficient of determination, over all entries, of both the fitted
        kernel K(t) on [0, t_max] and the fitted damping B(omega) on the BEM frequencies.
    dt : float, s
        Kernel sampling step.
    t_max : float, s
        Kernel duration used for the fit (should stay below pi / d_omega of the BEM grid).
    max_order : int
        Largest state dimension tried.
    tail_power : float or None
        Exponent of the high-frequency tail of B(omega) used for the kernel beyond the last BEM
        frequency (None: hard truncation). See :func:`retardation_kernel`.
    tail_extent : float
        The tail runs up to ``tail_extent`` times the last BEM frequency.
    passivity_grid : int
        Number of log-spaced frequencies of the passivity check, 1e-3 .. 1e3 rad/s.
    """

    r2_target: float = 0.99
    dt: float = 0.1
    t_max: float = 10.0
    max_order: int = 120
    tail_power: float | None = 3.0
    tail_extent: float = 3.0
    passivity_grid: int = 2000


@dataclass(frozen=True)
class RadiationStateSpace:
    """Fitted radiation model in the model's DOFs (SI units per DOF pair).

    Attributes
    ----------
    a_r : (n_x, n_x) ndarray, 1/s
    b_r : (n_x, n) ndarray
    c_r : (n, n_x) ndarray
    d_r : (n, n) ndarray
        Zero (the kernel has no impulse).
    a_inf : (n, n) ndarray
        Infinite-frequency added mass.
    r2_kernel : float
        R^2 of the fitted kernel against the BEM kernel on ``[0, t_max]``.
    passive : bool
        Re G(i omega) >= 0 on the check grid after enforcement.
    min_eig_re : float
        Smallest eigenvalue of the Hermitian part of G(i omega) over the check grid.
    """

    a_r: np.ndarray
    b_r: np.ndarray
    c_r: np.ndarray
    d_r: np.ndarray
    a_inf: np.ndarray
    r2_kernel: float
    passive: bool
    min_eig_re: float

    @property
    def order(self) -> int:
        return int(self.a_r.shape[0])

    def frequency_response(self, omegas) -> np.ndarray:
        """G(i omega) = C_r (i omega - A_r)^-1 B_r + D_r, shape (K, n, n)."""
        return _freq_resp(self.a_r, self.b_r, self.c_r, self.d_r, omegas)

    def added_mass(self, omegas) -> np.ndarray:
        """A(omega) = A_inf + Im G / omega reproduced by the fit."""
        g = self.frequency_response(omegas)
        return self.a_inf + g.imag / np.asarray(omegas, dtype=float)[:, None, None]

    def damping(self, omegas) -> np.ndarray:
        """B(omega) = Re G reproduced by the fit."""
        return self.frequency_response(omegas).real

    def kernel(self, times) -> np.ndarray:
        """K(t) = C_r exp(A_r t) B_r, shape (len(times), n, n)."""
        return np.array([self.c_r @ sla.expm(self.a_r * t) @ self.b_r for t in times])


def _freq_resp(a, b, c, d, omegas) -> np.ndarray:
    lam, v = np.linalg.eig(a)
    vb = np.linalg.solve(v, b)
    cv = c @ v
    w = np.asarray(omegas, dtype=float)
    return np.einsum("ik,wk,kj->wij", cv, 1.0 / (1j * w[:, None] - lam[None, :]), vb) + d


def _pchip_with_origin(omegas: np.ndarray, values: np.ndarray) -> PchipInterpolator:
    """Interpolant of values (K, n, n) in omega, with the value 0 at omega = 0 added."""
    w = np.concatenate([[0.0], omegas])
    v = np.concatenate([np.zeros((1,) + values.shape[1:]), values])
    return PchipInterpolator(w, v, axis=0)


def retardation_kernel(omegas, damping, times, d_omega: float = 0.005,
                       tail_power: float | None = None, tail_extent: float = 3.0) -> np.ndarray:
    """K(t) from B(omega) given on the BEM frequencies.

    B is interpolated monotonically (PCHIP) with B(0) = 0 and integrated by the trapezoidal rule
    on a fine grid of step ``d_omega``. Above the last BEM frequency omega_max the integral is
    truncated (``tail_power=None``) or continued up to ``tail_extent * omega_max`` with the
    power-law tail ``B(omega_max) (omega_max / omega)^tail_power``, which removes most of the
    Gibbs ripple of a hard truncation.
    """
    omegas = np.asarray(omegas, dtype=float)
    top = omegas[-1] * (tail_extent if tail_power is not None else 1.0)
    n_fine = int(np.ceil(top / d_omega)) + 1
    fine = np.linspace(0.0, top, n_fine)
    step = fine[1] - fine[0]
    inside = fine <= omegas[-1]
    b_fine = np.empty((fine.size,) + np.shape(damping)[1:])
    b_fine[inside] = _pchip_with_origin(omegas, np.asarray(damping))(fine[inside])
    if tail_power is not None:
        ratio = (omegas[-1] / fine[~inside]) ** tail_power
        b_fine[~inside] = ratio[:, None, None] * np.asarray(damping)[-1]
    weights = np.full(fine.size, step)
    weights[0] = weights[-1] = 0.5 * step
    cos = np.cos(np.outer(np.asarray(times, dtype=float), fine)) * weights
    return (2.0 / np.pi) * np.einsum("tw,wij->tij", cos, b_fine)


def _hankel_svd(h: np.ndarray, rows: int):
    """SVD of the block Hankel matrix of Markov parameters h[k] = K(k dt), and its shift."""
    cols = h.shape[0] - rows - 1
    h0 = np.block([[h[i + j] for j in range(cols)] for i in range(rows)])
    h1 = np.block([[h[i + j + 1] for j in range(cols)] for i in range(rows)])
    u, s, vt = np.linalg.svd(h0, full_matrices=False)
    return u, s, vt, h1


def _era(svd, order: int, p: int, m: int):
    """ERA realisation of the given order: h[k] ~ c_d a_d^k b_d."""
    u, s, vt, h1 = svd
    u, s, vt = u[:, :order], s[:order], vt[:order]
    s_half = np.sqrt(s)
    a_d = (u.T @ h1 @ vt.T) / np.outer(s_half, s_half)
    b_d = (s_half[:, None] * vt)[:, :m]
    c_d = (u * s_half)[:p, :]
    return a_d, b_d, c_d


def _to_continuous(a_d: np.ndarray, dt: float) -> np.ndarray:
    """Continuous A with exp(A dt) ~ a_d, poles forced into the open left half-plane."""
    lam, v = np.linalg.eig(a_d)
    s = np.empty_like(lam)
    for k, val in enumerate(lam):
        if abs(val.imag) < 1e-12 and val.real < 0.0:
            val = complex(abs(val.real), 0.0)  # no real continuous equivalent: keep the decay
        s[k] = np.log(val) / dt
    unstable = s.real >= -1e-6
    s[unstable] = -np.abs(s[unstable].real) - 1e-3 + 1j * s[unstable].imag
    a_c = (v * s) @ np.linalg.inv(v)
    return np.real_if_close(a_c, tol=1e6).real


def _refit_c(a_c: np.ndarray, b_c: np.ndarray, h: np.ndarray, dt: float) -> np.ndarray:
    """Least-squares C with C exp(A t_k) B ~ h[k]."""
    step = sla.expm(a_c * dt)
    phi, blocks = b_c.copy(), []
    for _ in range(h.shape[0]):
        blocks.append(phi)
        phi = step @ phi
    design = np.concatenate(blocks, axis=1)          # (n_x, m K)
    target = np.concatenate(list(h), axis=1)         # (p, m K)
    c_t, *_ = np.linalg.lstsq(design.T, target.T, rcond=None)
    return c_t.T


def _kernel_of(a_c, b_c, c_c, n_samples: int, dt: float) -> np.ndarray:
    step = sla.expm(a_c * dt)
    phi, out = b_c.copy(), []
    for _ in range(n_samples):
        out.append(c_c @ phi)
        phi = step @ phi
    return np.array(out)


def _scores(a, b, c, d, kernel, damping, omegas, dt) -> tuple[float, float]:
    """R^2 of the fitted kernel and of the fitted B(omega)."""
    r2 = r_squared(kernel, _kernel_of(a, b, c, kernel.shape[0], dt))
    return r2, r_squared(damping, _freq_resp(a, b, c, d, omegas).real)


def r_squared(reference: np.ndarray, fitted: np.ndarray) -> float:
    """1 - SS_res / SS_tot over all entries."""
    ss_res = np.sum((reference - fitted) ** 2)
    ss_tot = np.sum((reference - reference.mean()) ** 2)
    return float(1.0 - ss_res / ss_tot)


def passivity_margin(a, b, c, d, omegas) -> tuple[float, np.ndarray, np.ndarray]:
    """Smallest eigenvalue of (G + G^H)/2 over ``omegas``; also per-frequency minima and vectors."""
    g = _freq_resp(a, b, c, d, omegas)
    herm = 0.5 * (g + np.conj(np.swapaxes(g, 1, 2)))
    lam, vec = np.linalg.eigh(herm)
    return float(lam[:, 0].min()), lam[:, 0], vec[:, :, 0]


def enforce_passivity(a, b, c, d, omegas, scale: float, iterations: int = 30) -> np.ndarray:
    """Smallest-norm perturbation of C that makes Re G(i omega) >= 0 on ``omegas``.

    Each pass linearises the smallest eigenvalue at the violating frequencies,
    ``v^H Re(dC R v) >= -lambda + eps`` with ``R = (i omega - A)^-1 B``, and takes the
    minimum-Frobenius-norm dC meeting those constraints with equality.
    """
    c = c.copy()
    eps = 1e-6 * scale
    lam_a, v_a = np.linalg.eig(a)
    v_b = np.linalg.solve(v_a, b)
    for _ in range(iterations):
        _, lam, vec = passivity_margin(a, b, c, d, omegas)
        bad = np.nonzero(lam < 0.0)[0]
        if bad.size == 0:
            return c
        # keep the worst violation of each run of consecutive bad frequencies
        runs = np.split(bad, np.nonzero(np.diff(bad) > 1)[0] + 1)
        picks = [run[np.argmin(lam[run])] for run in runs]
        rows, rhs = [], []
        for k in picks:
            r = v_a @ (v_b / (1j * omegas[k] - lam_a)[:, None])   # (n_x, n) = (i w - A)^-1 B
            v = vec[k]
            rows.append(np.real(np.outer(np.conj(v), r @ v)).ravel())
            rhs.append(-lam[k] + eps)
        g_mat, rhs = np.array(rows), np.array(rhs)
        delta = g_mat.T @ np.linalg.lstsq(g_mat @ g_mat.T, rhs, rcond=None)[0]
        c = c + delta.reshape(c.shape)
    return c


def fit_radiation(omegas, added_mass, damping, settings: FitSettings | None = None
                  ) -> tuple[RadiationStateSpace, dict]:
    """Fit the Cummins radiation model to BEM coefficients in the model's DOFs.

    Parameters
    ----------
    omegas : (K,) array, rad/s, increasing and uniformly fine enough for ``settings.t_max``
    added_mass, damping : (K, n, n) arrays
    settings : FitSettings, optional

    Returns
    -------
    RadiationStateSpace
    dict
        Diagnostics: ``a_inf_spread`` (max over omega of ||A(omega) - Im G/omega - A_inf|| /
        ||A_inf||), ``orders_tried`` (order -> (R^2 kernel, R^2 B(omega))), ``passivity_fixed``,
        ``times`` and ``kernel`` (the BEM kernel that was fitted).
    """
    settings = settings or FitSettings()
    omegas = np.asarray(omegas, dtype=float)
    damping = 0.5 * (np.asarray(damping) + np.swapaxes(damping, 1, 2))
    added_mass = 0.5 * (np.asarray(added_mass) + np.swapaxes(added_mass, 1, 2))
    n_samples = int(round(settings.t_max / settings.dt)) + 1
    times = settings.dt * np.arange(n_samples)
    kernel = retardation_kernel(omegas, damping, times, tail_power=settings.tail_power,
                                tail_extent=settings.tail_extent)
    n = kernel.shape[1]
    rows = (n_samples - 1) // 2
    svd = _hankel_svd(kernel, rows)
    sv = svd[1]
    check = np.logspace(-3, 3, settings.passivity_grid)
    scale = float(np.abs(damping).max())
    tried: dict[int, float] = {}
    best = None
    order = 2
    while order <= min(settings.max_order, sv.size):
        a_d, b_d, _ = _era(svd, order, n, n)
        a_c = _to_continuous(a_d, settings.dt)
        b_c = b_d
        c_c = _refit_c(a_c, b_c, kernel, settings.dt)
        d_c = np.zeros((n, n))
        margin, fixed = -np.inf, False
        r2, r2_b = _scores(a_c, b_c, c_c, d_c, kernel, damping, omegas, settings.dt)
        if min(r2, r2_b) >= settings.r2_target:   # passivity work only for candidate orders
            margin, _, _ = passivity_margin(a_c, b_c, c_c, d_c, check)
            fixed = margin < 0.0
            if fixed:
                c_c = enforce_passivity(a_c, b_c, c_c, d_c, check, scale)
                margin, _, _ = passivity_margin(a_c, b_c, c_c, d_c, check)
                r2, r2_b = _scores(a_c, b_c, c_c, d_c, kernel, damping, omegas, settings.dt)
        tried[order] = (r2, r2_b)
        LOG.info("radiation fit: order %d, R^2 kernel %.5f, B(omega) %.5f, passivity margin %.3g",
                 order, r2, r2_b, margin)
        best = (a_c, b_c, c_c, d_c, r2, margin, fixed)
        if min(r2, r2_b) >= settings.r2_target and margin >= -1e-9 * scale:
            break
        order += max(1, n // 4) if order >= n else 2
    if best is None:
        raise ValueError("no kernel samples to fit")
    if not np.isfinite(best[5]):   # no order met the target: still check and enforce passivity
        a_c, b_c, c_c, d_c = best[:4]
        c_c = enforce_passivity(a_c, b_c, c_c, d_c, check, scale)
        margin, _, _ = passivity_margin(a_c, b_c, c_c, d_c, check)
        r2, _ = _scores(a_c, b_c, c_c, d_c, kernel, damping, omegas, settings.dt)
        best = (a_c, b_c, c_c, d_c, r2, margin, True)
    a_c, b_c, c_c, d_c, r2, margin, fixed = best
    # A_inf: least squares of A(omega) = A_inf + Im G(i omega) / omega over the BEM band
    g_fit = _freq_resp(a_c, b_c, c_c, d_c, omegas)
    per_omega = added_mass - g_fit.imag / omegas[:, None, None]
    a_inf = per_omega.mean(axis=0)
    spread = float(max(np.linalg.norm(p - a_inf) for p in per_omega) / np.linalg.norm(a_inf))
    if r2 < settings.r2_target:
        LOG.warning("radiation fit reached order %d with R^2 %.4f < %.4f", a_c.shape[0], r2,
                    settings.r2_target)
    model = RadiationStateSpace(a_c, b_c, c_c, d_c, a_inf, r2, bool(margin >= -1e-9 * scale),
                                margin)
    return model, {"a_inf_spread": spread, "orders_tried": tried, "passivity_fixed": fixed,
                   "times": times, "kernel": kernel}
