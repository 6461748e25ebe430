"""Hydrodynamic set ``strip`` and its CasADi interpolants (replaces thesis Fig. 9.19)."""

import casadi
import numpy as np
import pytest

from floatroad_runtime.errors import InputError
from floatroad_runtime.hydro.coefficients import HydroCoefficients
from floatroad_runtime.hydro.natural_frequency import natural_frequency
from floatroad_runtime.hydro.sets import strip_interpolants, strip_set, strip_table

GEOM = dict(width=5.4, height=1.6, density=102.5, depth=1.1)


def test_strip_set_uses_hinge_pitch_for_end_pontoons_and_centre_pitch_elsewhere():
    lengths = np.array([3.0, 3.5, 4.0, 3.5, 3.0])
    hc = strip_set(lengths, **GEOM, n_modes=40)
    assert isinstance(hc, HydroCoefficients) and hc.label == "strip" and hc.n_pontoons == 5
    hinge = natural_frequency("pitch_hinge", 3.0, n_modes=40, **GEOM)
    centre = natural_frequency("pitch_centre", 4.0, n_modes=40, **GEOM)
    heave = natural_frequency("heave", 3.5, n_modes=40, **GEOM)
    assert hc.added_mass_pitch[0] == pytest.approx(hinge.m_f)
    assert hc.damping_pitch[-1] == pytest.approx(hinge.c_d)
    assert hc.added_mass_pitch[2] == pytest.approx(centre.m_f)
    assert hc.damping_heave[1] == pytest.approx(heave.c_d)
    assert np.allclose(hc.buoyancy, 1000 * 9.81 * 5.4)
    # mirror invariance: reversing the road reverses the parameters
    rev = strip_set(lengths[::-1], **GEOM, n_modes=40)
    assert np.allclose(rev.damping_pitch, hc.damping_pitch[::-1])
    assert np.all(hc.damping_heave > 0) and np.all(hc.damping_pitch > 0)


def test_unknown_option_is_rejected_with_its_name():
    with pytest.raises(InputError, match="tolerance"):
        strip_set([3.5, 3.5], **GEOM, tolerance=1e-3)


def test_bad_lengths_are_rejected():
    with pytest.raises(InputError, match="pontoon length"):
        strip_set([3.5, -1.0], **GEOM)


def test_interpolants_reproduce_table_and_are_smooth_in_length():
    grid = np.arange(2.5, 5.01, 0.5)
    f = strip_interpolants(**GEOM, lengths=grid, n_modes=40)
    mids = 0.5 * (grid[:-1] + grid[1:])
    exact = strip_table(mids, **GEOM, n_modes=40)
    for key in ("m_f_heave", "c_d_heave", "m_f_pitch_hinge", "c_d_pitch_centre"):
        fn = f[key]
        assert isinstance(fn, casadi.Function)
        at_nodes = np.array([float(fn(L)) for L in grid])
        assert np.allclose(at_nodes, strip_table(grid, **GEOM, n_modes=40)[key], rtol=1e-9)
        between = np.array([float(fn(L)) for L in mids])
        assert np.allclose(between, exact[key], rtol=5e-3), key
    L = casadi.MX.sym("L")
    grad = casadi.Function("g", [L], [casadi.jacobian(f["m_f_heave"](L), L)])
    assert np.isfinite(float(grad(3.5)))
