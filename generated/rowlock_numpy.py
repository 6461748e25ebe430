# GENERATED FILE - DO NOT EDIT.
# Template: templates/numpy_elements.py.j2 (schematization 'rowlock').
# Regenerate with: floatroad-sim derive --schematization rowlock
"""Element matrices of the rowlock schematization as plain NumPy functions.

prototype row-lock (thesis §9.3.2, §11.2): rotational spring k_rot and damper c_rot on the relative rotation, in parallel with the vertical spring k and dashpot c

Every function broadcasts its arguments (scalars or arrays of equal shape ``S``) and returns an
array of shape ``S + (rows, columns)``, so all elements of one kind are evaluated in one call.
Derived by Lagrange's equations in ``derive/`` (thesis App. III) and cross-checked there against
the displacement method (App. II).
"""

import numpy as np

SCHEMATIZATION = "rowlock"
#: (kind, measure, parameter, unit, height as a fraction of h) of every joint element.
JOINT_ELEMENTS = (
    ("spring", "vertical", "k", "N/m", "0"),
    ("dashpot", "vertical", "c", "Ns/m", "0"),
    ("spring", "rotation", "k_rot", "Nm/rad", "0"),
    ("dashpot", "rotation", "c_rot", "Nms/rad", "0"),
)
JOINT_PARAMETERS = ("k", "c", "k_rot", "c_rot", )
#: name -> (argument names, row labels, column labels)
SIGNATURES = {
    "pontoon_left_mass": (['L', 'B', 'h', 'rho0', 'mf_w', 'mf_t'], ['theta'], ['theta']),
    "pontoon_left_damping": (['L', 'cd_w', 'cd_t'], ['theta'], ['theta']),
    "pontoon_left_stiffness": (['L', 'kd'], ['theta'], ['theta']),
    "pontoon_left_load": (['L', 'xi'], ['theta'], ['P']),
    "pontoon_mid_mass": (['L', 'B', 'h', 'rho0', 'mf_w', 'mf_t'], ['w', 'theta'], ['w', 'theta']),
    "pontoon_mid_damping": (['L', 'cd_w', 'cd_t'], ['w', 'theta'], ['w', 'theta']),
    "pontoon_mid_stiffness": (['L', 'kd'], ['w', 'theta'], ['w', 'theta']),
    "pontoon_mid_load": (['L', 'xi'], ['w', 'theta'], ['P']),
    "pontoon_right_mass": (['L', 'B', 'h', 'rho0', 'mf_w', 'mf_t'], ['theta'], ['theta']),
    "pontoon_right_damping": (['L', 'cd_w', 'cd_t'], ['theta'], ['theta']),
    "pontoon_right_stiffness": (['L', 'kd'], ['theta'], ['theta']),
    "pontoon_right_load": (['L', 'xi'], ['theta'], ['P']),
    "joint_left_mid_stiffness": (['L_l', 'L_r', 'h', 'k', 'k_rot'], ['l_theta', 'r_w', 'r_theta'], ['l_theta', 'r_w', 'r_theta']),
    "joint_left_mid_damping": (['L_l', 'L_r', 'h', 'c', 'c_rot'], ['l_theta', 'r_w', 'r_theta'], ['l_theta', 'r_w', 'r_theta']),
    "joint_left_mid_measures": (['L_l', 'L_r', 'h'], ['k', 'c', 'k_rot', 'c_rot'], ['l_theta', 'r_w', 'r_theta']),
    "joint_mid_mid_stiffness": (['L_l', 'L_r', 'h', 'k', 'k_rot'], ['l_w', 'l_theta', 'r_w', 'r_theta'], ['l_w', 'l_theta', 'r_w', 'r_theta']),
    "joint_mid_mid_damping": (['L_l', 'L_r', 'h', 'c', 'c_rot'], ['l_w', 'l_theta', 'r_w', 'r_theta'], ['l_w', 'l_theta', 'r_w', 'r_theta']),
    "joint_mid_mid_measures": (['L_l', 'L_r', 'h'], ['k', 'c', 'k_rot', 'c_rot'], ['l_w', 'l_theta', 'r_w', 'r_theta']),
    "joint_mid_right_stiffness": (['L_l', 'L_r', 'h', 'k', 'k_rot'], ['l_w', 'l_theta', 'r_theta'], ['l_w', 'l_theta', 'r_theta']),
    "joint_mid_right_damping": (['L_l', 'L_r', 'h', 'c', 'c_rot'], ['l_w', 'l_theta', 'r_theta'], ['l_w', 'l_theta', 'r_theta']),
    "joint_mid_right_measures": (['L_l', 'L_r', 'h'], ['k', 'c', 'k_rot', 'c_rot'], ['l_w', 'l_theta', 'r_theta']),
}


def _arrays(*args):
    return np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in args))


def pontoon_left_mass(L, B, h, rho0, mf_w, mf_t):
    """Mass matrix of a left pontoon.

    Rows: theta; columns: theta.
    Returns shape ``broadcast(arguments).shape + (1, 1)``.
    """
    L, B, h, rho0, mf_w, mf_t = _arrays(L, B, h, rho0, mf_w, mf_t)
    out = np.zeros(L.shape + (1, 1))
    x0 = 4*L**2
    out[..., 0, 0] = (1/12)*B*L*(h**3*rho0 + h**2*mf_t + h*rho0*x0 + mf_t*x0)
    return out


def pontoon_left_damping(L, cd_w, cd_t):
    """Damping matrix of a left pontoon.

    Rows: theta; columns: theta.
    Returns shape ``broadcast(arguments).shape + (1, 1)``.
    """
    L, cd_w, cd_t = _arrays(L, cd_w, cd_t)
    out = np.zeros(L.shape + (1, 1))
    out[..., 0, 0] = L*cd_t
    return out


def pontoon_left_stiffness(L, kd):
    """Stiffness matrix of a left pontoon.

    Rows: theta; columns: theta.
    Returns shape ``broadcast(arguments).shape + (1, 1)``.
    """
    L, kd = _arrays(L, kd)
    out = np.zeros(L.shape + (1, 1))
    out[..., 0, 0] = (1/3)*L**3*kd
    return out


def pontoon_left_load(L, xi):
    """Generalized force of a unit downward load at xi on a left pontoon (column vector).

    Rows: theta; columns: P.
    Returns shape ``broadcast(arguments).shape + (1, 1)``.
    """
    L, xi = _arrays(L, xi)
    out = np.zeros(L.shape + (1, 1))
    out[..., 0, 0] = xi
    return out


def pontoon_mid_mass(L, B, h, rho0, mf_w, mf_t):
    """Mass matrix of a mid pontoon.

    Rows: w, theta; columns: w, theta.
    Returns shape ``broadcast(arguments).shape + (2, 2)``.
    """
    L, B, h, rho0, mf_w, mf_t = _arrays(L, B, h, rho0, mf_w, mf_t)
    out = np.zeros(L.shape + (2, 2))
    x0 = h*rho0
    x1 = B*L
    x2 = L**2
    out[..., 0, 0] = x1*(mf_w + x0)
    out[..., 1, 1] = (1/12)*x1*(h**3*rho0 + h**2*mf_t + mf_t*x2 + x0*x2)
    return out


def pontoon_mid_damping(L, cd_w, cd_t):
    """Damping matrix of a mid pontoon.

    Rows: w, theta; columns: w, theta.
    Returns shape ``broadcast(arguments).shape + (2, 2)``.
    """
    L, cd_w, cd_t = _arrays(L, cd_w, cd_t)
    out = np.zeros(L.shape + (2, 2))
    out[..., 0, 0] = L*cd_w
    out[..., 1, 1] = L*cd_t
    return out


def pontoon_mid_stiffness(L, kd):
    """Stiffness matrix of a mid pontoon.

    Rows: w, theta; columns: w, theta.
    Returns shape ``broadcast(arguments).shape + (2, 2)``.
    """
    L, kd = _arrays(L, kd)
    out = np.zeros(L.shape + (2, 2))
    out[..., 0, 0] = L*kd
    out[..., 1, 1] = (1/12)*L**3*kd
    return out


def pontoon_mid_load(L, xi):
    """Generalized force of a unit downward load at xi on a mid pontoon (column vector).

    Rows: w, theta; columns: P.
    Returns shape ``broadcast(arguments).shape + (2, 1)``.
    """
    L, xi = _arrays(L, xi)
    out = np.zeros(L.shape + (2, 1))
    out[..., 0, 0] = 1
    out[..., 1, 0] = -1/2*L + xi
    return out


def pontoon_right_mass(L, B, h, rho0, mf_w, mf_t):
    """Mass matrix of a right pontoon.

    Rows: theta; columns: theta.
    Returns shape ``broadcast(arguments).shape + (1, 1)``.
    """
    L, B, h, rho0, mf_w, mf_t = _arrays(L, B, h, rho0, mf_w, mf_t)
    out = np.zeros(L.shape + (1, 1))
    x0 = 4*L**2
    out[..., 0, 0] = (1/12)*B*L*(h**3*rho0 + h**2*mf_t + h*rho0*x0 + mf_t*x0)
    return out


def pontoon_right_damping(L, cd_w, cd_t):
    """Damping matrix of a right pontoon.

    Rows: theta; columns: theta.
    Returns shape ``broadcast(arguments).shape + (1, 1)``.
    """
    L, cd_w, cd_t = _arrays(L, cd_w, cd_t)
    out = np.zeros(L.shape + (1, 1))
    out[..., 0, 0] = L*cd_t
    return out


def pontoon_right_stiffness(L, kd):
    """Stiffness matrix of a right pontoon.

    Rows: theta; columns: theta.
    Returns shape ``broadcast(arguments).shape + (1, 1)``.
    """
    L, kd = _arrays(L, kd)
    out = np.zeros(L.shape + (1, 1))
    out[..., 0, 0] = (1/3)*L**3*kd
    return out


def pontoon_right_load(L, xi):
    """Generalized force of a unit downward load at xi on a right pontoon (column vector).

    Rows: theta; columns: P.
    Returns shape ``broadcast(arguments).shape + (1, 1)``.
    """
    L, xi = _arrays(L, xi)
    out = np.zeros(L.shape + (1, 1))
    out[..., 0, 0] = -L + xi
    return out


def joint_left_mid_stiffness(L_l, L_r, h, k, k_rot):
    """Stiffness matrix of a joint between a left and a mid pontoon.

    Rows: l_theta, r_w, r_theta; columns: l_theta, r_w, r_theta.
    Returns shape ``broadcast(arguments).shape + (3, 3)``.
    """
    L_l, L_r, h, k, k_rot = _arrays(L_l, L_r, h, k, k_rot)
    out = np.zeros(L_l.shape + (3, 3))
    x0 = L_l*k
    x1 = -x0
    x2 = (1/2)*L_r
    x3 = -k_rot + x0*x2
    x4 = -k*x2
    out[..., 0, 0] = L_l**2*k + k_rot
    out[..., 0, 1] = x1
    out[..., 0, 2] = x3
    out[..., 1, 0] = x1
    out[..., 1, 1] = k
    out[..., 1, 2] = x4
    out[..., 2, 0] = x3
    out[..., 2, 1] = x4
    out[..., 2, 2] = (1/4)*L_r**2*k + k_rot
    return out


def joint_left_mid_damping(L_l, L_r, h, c, c_rot):
    """Damping matrix of a joint between a left and a mid pontoon.

    Rows: l_theta, r_w, r_theta; columns: l_theta, r_w, r_theta.
    Returns shape ``broadcast(arguments).shape + (3, 3)``.
    """
    L_l, L_r, h, c, c_rot = _arrays(L_l, L_r, h, c, c_rot)
    out = np.zeros(L_l.shape + (3, 3))
    x0 = L_l*c
    x1 = -x0
    x2 = (1/2)*L_r
    x3 = -c_rot + x0*x2
    x4 = -c*x2
    out[..., 0, 0] = L_l**2*c + c_rot
    out[..., 0, 1] = x1
    out[..., 0, 2] = x3
    out[..., 1, 0] = x1
    out[..., 1, 1] = c
    out[..., 1, 2] = x4
    out[..., 2, 0] = x3
    out[..., 2, 1] = x4
    out[..., 2, 2] = (1/4)*L_r**2*c + c_rot
    return out


def joint_left_mid_measures(L_l, L_r, h):
    """Rows r_e with delta_e = r_e . q for the joint elements (k, c, k_rot, c_rot).

    Rows: k, c, k_rot, c_rot; columns: l_theta, r_w, r_theta.
    Returns shape ``broadcast(arguments).shape + (4, 3)``.
    """
    L_l, L_r, h = _arrays(L_l, L_r, h)
    out = np.zeros(L_l.shape + (4, 3))
    x0 = (1/2)*L_r
    out[..., 0, 0] = L_l
    out[..., 0, 1] = -1
    out[..., 0, 2] = x0
    out[..., 1, 0] = L_l
    out[..., 1, 1] = -1
    out[..., 1, 2] = x0
    out[..., 2, 0] = -1
    out[..., 2, 2] = 1
    out[..., 3, 0] = -1
    out[..., 3, 2] = 1
    return out


def joint_mid_mid_stiffness(L_l, L_r, h, k, k_rot):
    """Stiffness matrix of a joint between a mid and a mid pontoon.

    Rows: l_w, l_theta, r_w, r_theta; columns: l_w, l_theta, r_w, r_theta.
    Returns shape ``broadcast(arguments).shape + (4, 4)``.
    """
    L_l, L_r, h, k, k_rot = _arrays(L_l, L_r, h, k, k_rot)
    out = np.zeros(L_l.shape + (4, 4))
    x0 = (1/2)*k
    x1 = L_l*x0
    x2 = -k
    x3 = L_r*x0
    x4 = (1/4)*k
    x5 = -x1
    x6 = L_l*L_r*x4 - k_rot
    x7 = -x3
    out[..., 0, 0] = k
    out[..., 0, 1] = x1
    out[..., 0, 2] = x2
    out[..., 0, 3] = x3
    out[..., 1, 0] = x1
    out[..., 1, 1] = L_l**2*x4 + k_rot
    out[..., 1, 2] = x5
    out[..., 1, 3] = x6
    out[..., 2, 0] = x2
    out[..., 2, 1] = x5
    out[..., 2, 2] = k
    out[..., 2, 3] = x7
    out[..., 3, 0] = x3
    out[..., 3, 1] = x6
    out[..., 3, 2] = x7
    out[..., 3, 3] = L_r**2*x4 + k_rot
    return out


def joint_mid_mid_damping(L_l, L_r, h, c, c_rot):
    """Damping matrix of a joint between a mid and a mid pontoon.

    Rows: l_w, l_theta, r_w, r_theta; columns: l_w, l_theta, r_w, r_theta.
    Returns shape ``broadcast(arguments).shape + (4, 4)``.
    """
    L_l, L_r, h, c, c_rot = _arrays(L_l, L_r, h, c, c_rot)
    out = np.zeros(L_l.shape + (4, 4))
    x0 = (1/2)*c
    x1 = L_l*x0
    x2 = -c
    x3 = L_r*x0
    x4 = (1/4)*c
    x5 = -x1
    x6 = L_l*L_r*x4 - c_rot
    x7 = -x3
    out[..., 0, 0] = c
    out[..., 0, 1] = x1
    out[..., 0, 2] = x2
    out[..., 0, 3] = x3
    out[..., 1, 0] = x1
    out[..., 1, 1] = L_l**2*x4 + c_rot
    out[..., 1, 2] = x5
    out[..., 1, 3] = x6
    out[..., 2, 0] = x2
    out[..., 2, 1] = x5
    out[..., 2, 2] = c
    out[..., 2, 3] = x7
    out[..., 3, 0] = x3
    out[..., 3, 1] = x6
    out[..., 3, 2] = x7
    out[..., 3, 3] = L_r**2*x4 + c_rot
    return out


def joint_mid_mid_measures(L_l, L_r, h):
    """Rows r_e with delta_e = r_e . q for the joint elements (k, c, k_rot, c_rot).

    Rows: k, c, k_rot, c_rot; columns: l_w, l_theta, r_w, r_theta.
    Returns shape ``broadcast(arguments).shape + (4, 4)``.
    """
    L_l, L_r, h = _arrays(L_l, L_r, h)
    out = np.zeros(L_l.shape + (4, 4))
    x0 = (1/2)*L_l
    x1 = (1/2)*L_r
    out[..., 0, 0] = 1
    out[..., 0, 1] = x0
    out[..., 0, 2] = -1
    out[..., 0, 3] = x1
    out[..., 1, 0] = 1
    out[..., 1, 1] = x0
    out[..., 1, 2] = -1
    out[..., 1, 3] = x1
    out[..., 2, 1] = -1
    out[..., 2, 3] = 1
    out[..., 3, 1] = -1
    out[..., 3, 3] = 1
    return out


def joint_mid_right_stiffness(L_l, L_r, h, k, k_rot):
    """Stiffness matrix of a joint between a mid and a right pontoon.

    Rows: l_w, l_theta, r_theta; columns: l_w, l_theta, r_theta.
    Returns shape ``broadcast(arguments).shape + (3, 3)``.
    """
    L_l, L_r, h, k, k_rot = _arrays(L_l, L_r, h, k, k_rot)
    out = np.zeros(L_l.shape + (3, 3))
    x0 = (1/2)*L_l
    x1 = k*x0
    x2 = L_r*k
    x3 = -k_rot + x0*x2
    out[..., 0, 0] = k
    out[..., 0, 1] = x1
    out[..., 0, 2] = x2
    out[..., 1, 0] = x1
    out[..., 1, 1] = (1/4)*L_l**2*k + k_rot
    out[..., 1, 2] = x3
    out[..., 2, 0] = x2
    out[..., 2, 1] = x3
    out[..., 2, 2] = L_r**2*k + k_rot
    return out


def joint_mid_right_damping(L_l, L_r, h, c, c_rot):
    """Damping matrix of a joint between a mid and a right pontoon.

    Rows: l_w, l_theta, r_theta; columns: l_w, l_theta, r_theta.
    Returns shape ``broadcast(arguments).shape + (3, 3)``.
    """
    L_l, L_r, h, c, c_rot = _arrays(L_l, L_r, h, c, c_rot)
    out = np.zeros(L_l.shape + (3, 3))
    x0 = (1/2)*L_l
    x1 = c*x0
    x2 = L_r*c
    x3 = -c_rot + x0*x2
    out[..., 0, 0] = c
    out[..., 0, 1] = x1
    out[..., 0, 2] = x2
    out[..., 1, 0] = x1
    out[..., 1, 1] = (1/4)*L_l**2*c + c_rot
    out[..., 1, 2] = x3
    out[..., 2, 0] = x2
    out[..., 2, 1] = x3
    out[..., 2, 2] = L_r**2*c + c_rot
    return out


def joint_mid_right_measures(L_l, L_r, h):
    """Rows r_e with delta_e = r_e . q for the joint elements (k, c, k_rot, c_rot).

    Rows: k, c, k_rot, c_rot; columns: l_w, l_theta, r_theta.
    Returns shape ``broadcast(arguments).shape + (4, 3)``.
    """
    L_l, L_r, h = _arrays(L_l, L_r, h)
    out = np.zeros(L_l.shape + (4, 3))
    x0 = (1/2)*L_l
    out[..., 0, 0] = 1
    out[..., 0, 1] = x0
    out[..., 0, 2] = L_r
    out[..., 1, 0] = 1
    out[..., 1, 1] = x0
    out[..., 1, 2] = L_r
    out[..., 2, 1] = -1
    out[..., 2, 2] = 1
    out[..., 3, 1] = -1
    out[..., 3, 2] = 1
    return out
