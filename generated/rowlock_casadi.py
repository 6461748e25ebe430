# GENERATED FILE - DO NOT EDIT.
# Template: templates/casadi_elements.py.j2 (schematization 'rowlock').
# Regenerate with: floatroad-sim derive --schematization rowlock
"""Element matrices of the rowlock schematization as CasADi functions.

prototype row-lock (thesis §9.3.2, §11.2): rotational spring k_rot and damper c_rot on the relative rotation, in parallel with the vertical spring k and dashpot c

Each ``casadi.Function`` takes scalar arguments (numbers, SX or MX, so pontoon lengths and joint
parameters can be NLP decision variables with exact derivatives) and returns a dense matrix.
Same expressions as the NumPy module of this schematization (derive/, thesis App. II-III).
"""

import casadi as ca

SCHEMATIZATION = "rowlock"
JOINT_PARAMETERS = ("k", "c", "k_rot", "c_rot", )


def _pontoon_left_mass():
    L, B, h, rho0, mf_w, mf_t = (ca.SX.sym(n) for n in ('L', 'B', 'h', 'rho0', 'mf_w', 'mf_t'))
    out = ca.SX.zeros(1, 1)
    x0 = 4*L**2
    out[0, 0] = (1/12)*B*L*(h**3*rho0 + h**2*mf_t + h*rho0*x0 + mf_t*x0)
    return ca.Function("pontoon_left_mass", [L, B, h, rho0, mf_w, mf_t], [out], ['L', 'B', 'h', 'rho0', 'mf_w', 'mf_t'], ["out"])


#: Mass matrix of a left pontoon; rows theta, columns theta.
pontoon_left_mass = _pontoon_left_mass()


def _pontoon_left_damping():
    L, cd_w, cd_t = (ca.SX.sym(n) for n in ('L', 'cd_w', 'cd_t'))
    out = ca.SX.zeros(1, 1)
    out[0, 0] = L*cd_t
    return ca.Function("pontoon_left_damping", [L, cd_w, cd_t], [out], ['L', 'cd_w', 'cd_t'], ["out"])


#: Damping matrix of a left pontoon; rows theta, columns theta.
pontoon_left_damping = _pontoon_left_damping()


def _pontoon_left_stiffness():
    L, kd = (ca.SX.sym(n) for n in ('L', 'kd'))
    out = ca.SX.zeros(1, 1)
    out[0, 0] = (1/3)*L**3*kd
    return ca.Function("pontoon_left_stiffness", [L, kd], [out], ['L', 'kd'], ["out"])


#: Stiffness matrix of a left pontoon; rows theta, columns theta.
pontoon_left_stiffness = _pontoon_left_stiffness()


def _pontoon_left_load():
    L, xi = (ca.SX.sym(n) for n in ('L', 'xi'))
    out = ca.SX.zeros(1, 1)
    out[0, 0] = xi
    return ca.Function("pontoon_left_load", [L, xi], [out], ['L', 'xi'], ["out"])


#: Generalized force of a unit downward load at xi on a left pontoon (column vector); rows theta, columns P.
pontoon_left_load = _pontoon_left_load()


def _pontoon_mid_mass():
    L, B, h, rho0, mf_w, mf_t = (ca.SX.sym(n) for n in ('L', 'B', 'h', 'rho0', 'mf_w', 'mf_t'))
    out = ca.SX.zeros(2, 2)
    x0 = h*rho0
    x1 = B*L
    x2 = L**2
    out[0, 0] = x1*(mf_w + x0)
    out[1, 1] = (1/12)*x1*(h**3*rho0 + h**2*mf_t + mf_t*x2 + x0*x2)
    return ca.Function("pontoon_mid_mass", [L, B, h, rho0, mf_w, mf_t], [out], ['L', 'B', 'h', 'rho0', 'mf_w', 'mf_t'], ["out"])


#: Mass matrix of a mid pontoon; rows w, theta, columns w, theta.
pontoon_mid_mass = _pontoon_mid_mass()


def _pontoon_mid_damping():
    L, cd_w, cd_t = (ca.SX.sym(n) for n in ('L', 'cd_w', 'cd_t'))
    out = ca.SX.zeros(2, 2)
    out[0, 0] = L*cd_w
    out[1, 1] = L*cd_t
    return ca.Function("pontoon_mid_damping", [L, cd_w, cd_t], [out], ['L', 'cd_w', 'cd_t'], ["out"])


#: Damping matrix of a mid pontoon; rows w, theta, columns w, theta.
pontoon_mid_damping = _pontoon_mid_damping()


def _pontoon_mid_stiffness():
    L, kd = (ca.SX.sym(n) for n in ('L', 'kd'))
    out = ca.SX.zeros(2, 2)
    out[0, 0] = L*kd
    out[1, 1] = (1/12)*L**3*kd
    return ca.Function("pontoon_mid_stiffness", [L, kd], [out], ['L', 'kd'], ["out"])


#: Stiffness matrix of a mid pontoon; rows w, theta, columns w, theta.
pontoon_mid_stiffness = _pontoon_mid_stiffness()


def _pontoon_mid_load():
    L, xi = (ca.SX.sym(n) for n in ('L', 'xi'))
    out = ca.SX.zeros(2, 1)
    out[0, 0] = 1
    out[1, 0] = -1/2*L + xi
    return ca.Function("pontoon_mid_load", [L, xi], [out], ['L', 'xi'], ["out"])


#: Generalized force of a unit downward load at xi on a mid pontoon (column vector); rows w, theta, columns P.
pontoon_mid_load = _pontoon_mid_load()


def _pontoon_right_mass():
    L, B, h, rho0, mf_w, mf_t = (ca.SX.sym(n) for n in ('L', 'B', 'h', 'rho0', 'mf_w', 'mf_t'))
    out = ca.SX.zeros(1, 1)
    x0 = 4*L**2
    out[0, 0] = (1/12)*B*L*(h**3*rho0 + h**2*mf_t + h*rho0*x0 + mf_t*x0)
    return ca.Function("pontoon_right_mass", [L, B, h, rho0, mf_w, mf_t], [out], ['L', 'B', 'h', 'rho0', 'mf_w', 'mf_t'], ["out"])


#: Mass matrix of a right pontoon; rows theta, columns theta.
pontoon_right_mass = _pontoon_right_mass()


def _pontoon_right_damping():
    L, cd_w, cd_t = (ca.SX.sym(n) for n in ('L', 'cd_w', 'cd_t'))
    out = ca.SX.zeros(1, 1)
    out[0, 0] = L*cd_t
    return ca.Function("pontoon_right_damping", [L, cd_w, cd_t], [out], ['L', 'cd_w', 'cd_t'], ["out"])


#: Damping matrix of a right pontoon; rows theta, columns theta.
pontoon_right_damping = _pontoon_right_damping()


def _pontoon_right_stiffness():
    L, kd = (ca.SX.sym(n) for n in ('L', 'kd'))
    out = ca.SX.zeros(1, 1)
    out[0, 0] = (1/3)*L**3*kd
    return ca.Function("pontoon_right_stiffness", [L, kd], [out], ['L', 'kd'], ["out"])


#: Stiffness matrix of a right pontoon; rows theta, columns theta.
pontoon_right_stiffness = _pontoon_right_stiffness()


def _pontoon_right_load():
    L, xi = (ca.SX.sym(n) for n in ('L', 'xi'))
    out = ca.SX.zeros(1, 1)
    out[0, 0] = -L + xi
    return ca.Function("pontoon_right_load", [L, xi], [out], ['L', 'xi'], ["out"])


#: Generalized force of a unit downward load at xi on a right pontoon (column vector); rows theta, columns P.
pontoon_right_load = _pontoon_right_load()


def _joint_left_mid_stiffness():
    L_l, L_r, h, k, k_rot = (ca.SX.sym(n) for n in ('L_l', 'L_r', 'h', 'k', 'k_rot'))
    out = ca.SX.zeros(3, 3)
    x0 = L_l*k
    x1 = -x0
    x2 = (1/2)*L_r
    x3 = -k_rot + x0*x2
    x4 = -k*x2
    out[0, 0] = L_l**2*k + k_rot
    out[0, 1] = x1
    out[0, 2] = x3
    out[1, 0] = x1
    out[1, 1] = k
    out[1, 2] = x4
    out[2, 0] = x3
    out[2, 1] = x4
    out[2, 2] = (1/4)*L_r**2*k + k_rot
    return ca.Function("joint_left_mid_stiffness", [L_l, L_r, h, k, k_rot], [out], ['L_l', 'L_r', 'h', 'k', 'k_rot'], ["out"])


#: Stiffness matrix of a joint between a left and a mid pontoon; rows l_theta, r_w, r_theta, columns l_theta, r_w, r_theta.
joint_left_mid_stiffness = _joint_left_mid_stiffness()


def _joint_left_mid_damping():
    L_l, L_r, h, c, c_rot = (ca.SX.sym(n) for n in ('L_l', 'L_r', 'h', 'c', 'c_rot'))
    out = ca.SX.zeros(3, 3)
    x0 = L_l*c
    x1 = -x0
    x2 = (1/2)*L_r
    x3 = -c_rot + x0*x2
    x4 = -c*x2
    out[0, 0] = L_l**2*c + c_rot
    out[0, 1] = x1
    out[0, 2] = x3
    out[1, 0] = x1
    out[1, 1] = c
    out[1, 2] = x4
    out[2, 0] = x3
    out[2, 1] = x4
    out[2, 2] = (1/4)*L_r**2*c + c_rot
    return ca.Function("joint_left_mid_damping", [L_l, L_r, h, c, c_rot], [out], ['L_l', 'L_r', 'h', 'c', 'c_rot'], ["out"])


#: Damping matrix of a joint between a left and a mid pontoon; rows l_theta, r_w, r_theta, columns l_theta, r_w, r_theta.
joint_left_mid_damping = _joint_left_mid_damping()


def _joint_left_mid_measures():
    L_l, L_r, h = (ca.SX.sym(n) for n in ('L_l', 'L_r', 'h'))
    out = ca.SX.zeros(4, 3)
    x0 = (1/2)*L_r
    out[0, 0] = L_l
    out[0, 1] = -1
    out[0, 2] = x0
    out[1, 0] = L_l
    out[1, 1] = -1
    out[1, 2] = x0
    out[2, 0] = -1
    out[2, 2] = 1
    out[3, 0] = -1
    out[3, 2] = 1
    return ca.Function("joint_left_mid_measures", [L_l, L_r, h], [out], ['L_l', 'L_r', 'h'], ["out"])


#: Rows r_e with delta_e = r_e . q for the joint elements (k, c, k_rot, c_rot); rows k, c, k_rot, c_rot, columns l_theta, r_w, r_theta.
joint_left_mid_measures = _joint_left_mid_measures()


def _joint_mid_mid_stiffness():
    L_l, L_r, h, k, k_rot = (ca.SX.sym(n) for n in ('L_l', 'L_r', 'h', 'k', 'k_rot'))
    out = ca.SX.zeros(4, 4)
    x0 = (1/2)*k
    x1 = L_l*x0
    x2 = -k
    x3 = L_r*x0
    x4 = (1/4)*k
    x5 = -x1
    x6 = L_l*L_r*x4 - k_rot
    x7 = -x3
    out[0, 0] = k
    out[0, 1] = x1
    out[0, 2] = x2
    out[0, 3] = x3
    out[1, 0] = x1
    out[1, 1] = L_l**2*x4 + k_rot
    out[1, 2] = x5
    out[1, 3] = x6
    out[2, 0] = x2
    out[2, 1] = x5
    out[2, 2] = k
    out[2, 3] = x7
    out[3, 0] = x3
    out[3, 1] = x6
    out[3, 2] = x7
    out[3, 3] = L_r**2*x4 + k_rot
    return ca.Function("joint_mid_mid_stiffness", [L_l, L_r, h, k, k_rot], [out], ['L_l', 'L_r', 'h', 'k', 'k_rot'], ["out"])


#: Stiffness matrix of a joint between a mid and a mid pontoon; rows l_w, l_theta, r_w, r_theta, columns l_w, l_theta, r_w, r_theta.
joint_mid_mid_stiffness = _joint_mid_mid_stiffness()


def _joint_mid_mid_damping():
    L_l, L_r, h, c, c_rot = (ca.SX.sym(n) for n in ('L_l', 'L_r', 'h', 'c', 'c_rot'))
    out = ca.SX.zeros(4, 4)
    x0 = (1/2)*c
    x1 = L_l*x0
    x2 = -c
    x3 = L_r*x0
    x4 = (1/4)*c
    x5 = -x1
    x6 = L_l*L_r*x4 - c_rot
    x7 = -x3
    out[0, 0] = c
    out[0, 1] = x1
    out[0, 2] = x2
    out[0, 3] = x3
    out[1, 0] = x1
    out[1, 1] = L_l**2*x4 + c_rot
    out[1, 2] = x5
    out[1, 3] = x6
    out[2, 0] = x2
    out[2, 1] = x5
    out[2, 2] = c
    out[2, 3] = x7
    out[3, 0] = x3
    out[3, 1] = x6
    out[3, 2] = x7
    out[3, 3] = L_r**2*x4 + c_rot
    return ca.Function("joint_mid_mid_damping", [L_l, L_r, h, c, c_rot], [out], ['L_l', 'L_r', 'h', 'c', 'c_rot'], ["out"])


#: Damping matrix of a joint between a mid and a mid pontoon; rows l_w, l_theta, r_w, r_theta, columns l_w, l_theta, r_w, r_theta.
joint_mid_mid_damping = _joint_mid_mid_damping()


def _joint_mid_mid_measures():
    L_l, L_r, h = (ca.SX.sym(n) for n in ('L_l', 'L_r', 'h'))
    out = ca.SX.zeros(4, 4)
    x0 = (1/2)*L_l
    x1 = (1/2)*L_r
    out[0, 0] = 1
    out[0, 1] = x0
    out[0, 2] = -1
    out[0, 3] = x1
    out[1, 0] = 1
    out[1, 1] = x0
    out[1, 2] = -1
    out[1, 3] = x1
    out[2, 1] = -1
    out[2, 3] = 1
    out[3, 1] = -1
    out[3, 3] = 1
    return ca.Function("joint_mid_mid_measures", [L_l, L_r, h], [out], ['L_l', 'L_r', 'h'], ["out"])


#: Rows r_e with delta_e = r_e . q for the joint elements (k, c, k_rot, c_rot); rows k, c, k_rot, c_rot, columns l_w, l_theta, r_w, r_theta.
joint_mid_mid_measures = _joint_mid_mid_measures()


def _joint_mid_right_stiffness():
    L_l, L_r, h, k, k_rot = (ca.SX.sym(n) for n in ('L_l', 'L_r', 'h', 'k', 'k_rot'))
    out = ca.SX.zeros(3, 3)
    x0 = (1/2)*L_l
    x1 = k*x0
    x2 = L_r*k
    x3 = -k_rot + x0*x2
    out[0, 0] = k
    out[0, 1] = x1
    out[0, 2] = x2
    out[1, 0] = x1
    out[1, 1] = (1/4)*L_l**2*k + k_rot
    out[1, 2] = x3
    out[2, 0] = x2
    out[2, 1] = x3
    out[2, 2] = L_r**2*k + k_rot
    return ca.Function("joint_mid_right_stiffness", [L_l, L_r, h, k, k_rot], [out], ['L_l', 'L_r', 'h', 'k', 'k_rot'], ["out"])


#: Stiffness matrix of a joint between a mid and a right pontoon; rows l_w, l_theta, r_theta, columns l_w, l_theta, r_theta.
joint_mid_right_stiffness = _joint_mid_right_stiffness()


def _joint_mid_right_damping():
    L_l, L_r, h, c, c_rot = (ca.SX.sym(n) for n in ('L_l', 'L_r', 'h', 'c', 'c_rot'))
    out = ca.SX.zeros(3, 3)
    x0 = (1/2)*L_l
    x1 = c*x0
    x2 = L_r*c
    x3 = -c_rot + x0*x2
    out[0, 0] = c
    out[0, 1] = x1
    out[0, 2] = x2
    out[1, 0] = x1
    out[1, 1] = (1/4)*L_l**2*c + c_rot
    out[1, 2] = x3
    out[2, 0] = x2
    out[2, 1] = x3
    out[2, 2] = L_r**2*c + c_rot
    return ca.Function("joint_mid_right_damping", [L_l, L_r, h, c, c_rot], [out], ['L_l', 'L_r', 'h', 'c', 'c_rot'], ["out"])


#: Damping matrix of a joint between a mid and a right pontoon; rows l_w, l_theta, r_theta, columns l_w, l_theta, r_theta.
joint_mid_right_damping = _joint_mid_right_damping()


def _joint_mid_right_measures():
    L_l, L_r, h = (ca.SX.sym(n) for n in ('L_l', 'L_r', 'h'))
    out = ca.SX.zeros(4, 3)
    x0 = (1/2)*L_l
    out[0, 0] = 1
    out[0, 1] = x0
    out[0, 2] = L_r
    out[1, 0] = 1
    out[1, 1] = x0
    out[1, 2] = L_r
    out[2, 1] = -1
    out[2, 2] = 1
    out[3, 1] = -1
    out[3, 2] = 1
    return ca.Function("joint_mid_right_measures", [L_l, L_r, h], [out], ['L_l', 'L_r', 'h'], ["out"])


#: Rows r_e with delta_e = r_e . q for the joint elements (k, c, k_rot, c_rot); rows k, c, k_rot, c_rot, columns l_w, l_theta, r_theta.
joint_mid_right_measures = _joint_mid_right_measures()
