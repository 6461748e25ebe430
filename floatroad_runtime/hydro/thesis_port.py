"""Thesis-literal port of ``wavediffraction.m`` and helpers (App. V.4, Figs V.6-V.9; §8, App. IV).

``method="thesis"``. Every quirk of the listing is kept on purpose (see docs/hydro.md, "Defects of
the thesis method"); the switches in :class:`ThesisOptions` only exist to show what each quirk does.
Lengths are dimensionless in units of ``l = g/omega^2`` (App. IV.2) except where the listing itself
mixes units:

* Q1  ``H`` is read from the parameter file in metres and never divided by ``l`` (K1.m, K2_vr.m,
  wavediffraction.m), so the depth used is ``H0 l`` metres, not ``H0``.
* Q2  the system matrix is ``ones(Nm+1) - C^2`` instead of ``eye(Nm+1) - C^2``; ``ones`` is rank
  one, which is why the thesis finds the matrix "almost singular" and truncates its SVD (App. IV.5).
* Q3  the SVD is truncated at the absolute singular-value tolerance 0.05 (``rank(A, 0.05)``).
* Q4  the deflection is sampled on ``x = 0 : l/Nm : L0/L``, i.e. on ``[0, l]``, not on ``[0, L]``,
  and ``w_m = mean(w)`` over those samples.
* Q5  ``cd = imag(Kappa)/(i omega)`` is purely imaginary; the real number is ``-cd/i``.
* Q6  ``mf = rho * mean(psi_0 ./ psi_0d)``, the ratio is exactly ``1-d`` (no factor ``l``).
* Q7  in R and T the constant term ``-1/(gamma K+(0))`` sits inside the residue sum (added Nm+1
  times).
* Q8  the short-wave variant (Fig. V.9) uses ``C00 = |alpha_0 - gamma|/gamma`` instead of eq IV.49.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from floatroad_runtime.hydro.dispersion import imaginary_roots, real_root

logger = logging.getLogger(__name__)

LOADS = ("uniform", "triangular", "trapezoidal")


@dataclass(frozen=True)
class ThesisOptions:
    """Switches for the port; the defaults are the literal Matlab behaviour.

    Attributes
    ----------
    n_modes : int
        N_m, number of imaginary roots (thesis uses 80, §8.1).
    svd_tol : float
        Absolute singular-value tolerance of the truncated SVD (Q3, listing: 0.05).
    scale_depth : bool
        ``False`` (literal, Q1): use H0 [m] as the dimensionless depth; ``True``: use H0/l.
    ones_matrix : bool
        ``True`` (literal, Q2): ``ones - C^2``; ``False``: ``eye - C^2``.
    short_wave : bool
        Use the one-mode short-wave amplitudes of Fig. V.9 (eqs 8.8, IV.50) instead of the SVD.
    g : float
        Gravitational acceleration used by the listing (9.81).
    """

    n_modes: int = 80
    svd_tol: float = 0.05
    scale_depth: bool = False
    ones_matrix: bool = True
    short_wave: bool = False
    g: float = 9.81


@dataclass(frozen=True)
class ThesisResult:
    """Outputs of ``wavediffraction.m`` (all as the listing defines them).

    Attributes
    ----------
    x : dimensionless sample points (Q4); w : complex deflection there [m] (uniform load) or
    theta : complex rotation [rad] (triangular/trapezoidal); response_mid : value at x = L/2 by
    eq 8.4 or 8.20; kappa : B q0 / w(L/2) (eqs 8.4-8.5) or B M0/(theta(L/2) L0) (eqs 8.20-8.21),
    the midpoint form the text uses; kappa_listing : the same with ``mean`` over the Q4 samples;
    k_d = Re kappa; c_d = imag(Im kappa/(i omega)) = -Im kappa/omega, the number the thesis reports
    (Q5; with the e^{i omega t} convention the physical damping is +Im kappa/omega);
    m_f_literal : Matlab ``mf`` (Q6); m_f_eq86 : rho l mean(psi_0/psi_0d) [kg/m^2] (eqs 8.6-8.7
    in metres); R, T : eqs 8.9-8.10 as coded (Q7); rank : rank kept by the SVD;
    singular_values : of the system matrix.
    """

    load: str
    period: float
    x: np.ndarray
    response: np.ndarray
    response_mean: complex
    response_mid: complex
    kappa: complex
    kappa_listing: complex
    k_d: float
    c_d: float
    m_f_literal: float
    m_f_eq86: float
    R: complex
    T: complex
    rank: int
    singular_values: np.ndarray
    d: float
    char_length: float


def _k_plus(z: np.ndarray, a_zero: float, gamma: float, roots2: np.ndarray,
            roots1: np.ndarray) -> np.ndarray:
    """K+(z) by the truncated infinite product, eq IV.24 as coded (g_plus loops of App. V.4)."""
    z = np.atleast_1d(np.asarray(z, dtype=complex))
    p2 = np.prod((1 + z[:, None] / roots2[None, :]) * np.exp(-z[:, None] / roots2[None, :]), axis=1)
    p1 = np.prod((1 + z[:, None] / roots1[None, :]) * np.exp(-z[:, None] / roots1[None, :]), axis=1)
    return (z + a_zero) / (z + gamma) * p2 / p1


def wavediffraction(period: float, depth: float = 1.6, length: float = 3.5, width: float = 5.4,
                    height: float = 1.6, density: float = 102.5, water_density: float = 1000.0,
                    q0: float = 1000.0, load: str = "uniform",
                    options: ThesisOptions | None = None) -> ThesisResult:
    """Run the thesis algorithm (App. V.4) for one period.

    Parameters follow ``hydrodynamic parameters.txt`` (Fig. V.2): depth H0 [m], length L0 [m],
    width B [m], height h [m], body density rho_0, water density rho, load amplitude q0 [N/m^2].
    ``load`` selects eq 8.2 (``uniform``) or eq 8.17b (``triangular`` = closing pontoon,
    ``trapezoidal`` = intermediate pontoon).
    """
    opt = options or ThesisOptions()
    if load not in LOADS:
        raise ValueError(f"load = {load!r}; allowed: {', '.join(LOADS)}")
    nm = int(opt.n_modes)
    omega = 2 * np.pi / period
    l_char = opt.g / omega**2
    d = density * height / (water_density * l_char)
    if d >= 1:
        raise ValueError(f"thesis method needs d = rho_0 h omega^2/(rho g) < 1, got d = {d:.3f}")
    H = depth / l_char if opt.scale_depth else depth  # Q1
    L = length / l_char

    a1 = imaginary_roots(1.0, H, nm)          # K1 imaginary roots (fsolve from n i pi/H)
    a2 = imaginary_roots(1.0 - d, H, nm)      # K2 imaginary roots
    gamma = real_root(1.0, H)                 # fzero(@K1, [0 2])
    a_zero = real_root(1.0 - d, H)            # fsolve(@K2_vr, 1/(1-d))
    alpha = np.concatenate(([a_zero], a2))    # alpha(:,2)

    kp_a = _k_plus(alpha, a_zero, gamma, a2, a1)
    kp_g = _k_plus(np.array([gamma]), a_zero, gamma, a2, a1)[0]
    kp_0 = a_zero / gamma
    th = np.tanh(alpha * H)
    k1_a = alpha * th - 1
    k1_gd = np.tanh(gamma * H) + gamma * (1 - np.tanh(gamma * H) ** 2) * H
    k2_ad = (1 - d) * th + (1 - d) * alpha * (1 - th**2) * H

    col = alpha**2 * np.exp(1j * alpha * L) * kp_a**2 * k1_a / k2_ad
    C = col[None, :] / (alpha[:, None] ** 2 * (alpha[None, :] + alpha[:, None]))
    f1, f2 = _forcing(load, alpha, L, kp_0)

    ident = np.ones((nm + 1, nm + 1)) if opt.ones_matrix else np.eye(nm + 1)
    A = ident - np.einsum("jk,km->jm", C, C)      # C^2 (einsum: no threaded BLAS for 81x81)
    if opt.short_wave:
        # Fig. V.9: one-mode amplitudes with C00 = |alpha_0 - gamma|/gamma (Q8).
        c00 = abs(a_zero - gamma) / gamma
        cj0 = C[:, 0]
        eta = cj0 * ((f1[0] + c00 * f2[0]) / (1 - c00**2)) + f2
        xi = cj0 * ((c00 * f1[0] + f2[0]) / (1 - c00**2)) + f1
        rank = 1
        s_all = np.linalg.svd(A, compute_uv=False)
    else:
        U, s, Vh = np.linalg.svd(A)
        s_all = s
        rank = int(np.sum(s > opt.svd_tol))
        sinv = np.zeros_like(s)
        sinv[:rank] = 1 / s[:rank]
        def pinv(b: np.ndarray) -> np.ndarray:  # V'\(Sinv*(U\b)) = V Sinv U^H b
            return np.einsum("kj,k->j", Vh.conj(), sinv * np.einsum("jk,j->k", U.conj(), b))

        def cdot(v: np.ndarray) -> np.ndarray:
            return np.einsum("jm,m->j", C, v)

        if load == "uniform":
            xi = pinv(cdot(f1) + f2)
            eta = xi
        else:
            xi = pinv(f1 + cdot(f2))
            eta = f2 + cdot(xi)

    x = np.linspace(0.0, length / L, nm + 1)        # Q4: x_end = L0/L = l
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        return _outputs(load, period, x, alpha, kp_a, kp_g, kp_0, k1_a, k1_gd, k2_ad, th, xi, eta,
                        L, gamma, omega, d, l_char, rank, s_all, width, length, q0,
                        water_density, opt.g)


def _outputs(load: str, period: float, x: np.ndarray, alpha: np.ndarray, kp_a: np.ndarray,
             kp_g: complex, kp_0: float, k1_a: np.ndarray, k1_gd: float, k2_ad: np.ndarray,
             th: np.ndarray, xi: np.ndarray, eta: np.ndarray, L: float, gamma: float,
             omega: float, d: float, l_char: float, rank: int, s_all: np.ndarray, width: float,
             length: float, q0: float, water_density: float, g: float) -> ThesisResult:
    """Deflection/rotation, Kappa, k_d, c_d, m_f, R and T as in App. V.4 (overflow of the Q4
    samples beyond x = L is part of the listing's behaviour and only affects ``*_listing``)."""
    coef = alpha**2 * kp_a / k2_ad                   # psi_0_jj prefactor
    ph_r = np.exp(-1j * alpha[:, None] * (x[None, :] - L))
    ph_l = np.exp(1j * alpha[:, None] * x[None, :])
    psi0 = -1j * np.sum(coef[:, None] * (ph_r * xi[:, None] + ph_l * eta[:, None]), axis=0)
    psi0d = -1j * np.sum((coef * alpha * th)[:, None] * (ph_r * xi[:, None] + ph_l * eta[:, None]),
                         axis=0)
    m_ratio = np.mean(psi0 / psi0d)
    q_scale = q0 / (water_density * g)
    mid_r = np.exp(-1j * alpha * (L / 2 - L))
    mid_l = np.exp(1j * alpha * L / 2)
    if load == "uniform":
        resp = 1j * psi0d * q_scale                                     # w(x), eq 8.3
        mid = np.sum(coef * alpha * th * (mid_r * xi + mid_l * eta)) * q_scale   # eq 8.4
        kappa = width * q0 / mid                                        # eq 8.5 (text)
        kappa_listing = width * q0 / np.mean(resp)                      # listing: mean(w)
    else:
        tcoef = coef * alpha**2 * th                                    # alpha^4 K+ tanh/K2'
        resp = np.sum(tcoef[:, None] * (-1j * ph_r * xi[:, None] + 1j * ph_l * eta[:, None]),
                      axis=0) * q_scale / l_char                        # theta(x), eq 8.16
        mid = np.sum(tcoef * (-1j * mid_r * xi + 1j * mid_l * eta)) * q_scale / l_char  # eq 8.20
        m0 = q0 * length**2 / (3.0 if load == "triangular" else 12.0)
        kappa = width * m0 / (mid * length)                             # eq 8.21 (text)
        kappa_listing = width * m0 / (np.mean(resp) * length)
    bracket = alpha**2 * np.exp(1j * alpha * L) * kp_a**2 * k1_a / (k2_ad * (alpha - gamma))
    # constant terms: eqs 8.9-8.10 (uniform), 8.23-8.24 (triangular, trapezoidal); K+(0) = K-(0)
    c_r, c_t = {
        "uniform": (-1 / (gamma * kp_0), -1 / (gamma * kp_0)),
        "triangular": (-1j / (gamma**2 * L * kp_0), 1j / (gamma**2 * L * kp_0)),
        "trapezoidal": (1 / (2 * gamma * kp_0) - 1j / (gamma**2 * L * kp_0),
                        1 / (2 * gamma * kp_0) + 1j / (gamma**2 * L * kp_0)),
    }[load]
    R = np.sum(1j / (kp_g * k1_gd) * (bracket * xi + c_r))                         # Q7
    T = np.sum(-1j * np.exp(-1j * gamma * L) / (kp_g * k1_gd) * (bracket * eta + c_t))
    logger.debug("thesis port T=%.3f s: d=%.4f L=%.4f rank=%d", period, d, L, rank)
    return ThesisResult(
        load=load, period=period, x=x, response=resp, response_mean=complex(np.mean(resp)),
        response_mid=complex(mid), kappa=complex(kappa), k_d=float(kappa.real),
        c_d=float(-kappa.imag / omega), kappa_listing=complex(kappa_listing),
        m_f_literal=float(water_density * m_ratio.real),
        m_f_eq86=float(water_density * l_char * m_ratio.real), R=complex(R), T=complex(T),
        rank=rank, singular_values=s_all, d=d, char_length=l_char)


def _forcing(load: str, alpha: np.ndarray, L: float, kp_0: float) -> tuple[np.ndarray, np.ndarray]:
    """Right-hand sides f_j^1, f_j^2: eq 8.2 (uniform) and eq 8.17b (triangular, trapezoidal)."""
    base = 1 / (alpha**3 * kp_0)
    if load == "uniform":
        return base, base.copy()
    if load == "triangular":
        return base * (1j / (alpha * L) + 1), -1j / (alpha**4 * L * kp_0)
    return base * (1j / (alpha * L) + 0.5), -base * (1j / (alpha * L) + 0.5)
