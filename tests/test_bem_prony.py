"""The finite-depth Green function's Prony fit is seeded and checked (docs/bem.md,
Reproducibility): the same k H gives the same fit in any Green-function instance, and a
degenerate draw is never accepted."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("capytaine")

import capytaine as cpt

from floatroad_runtime.hydro.bem.geometry import RoadGeometry
from floatroad_runtime.hydro.bem.mesh import MeshSettings
from floatroad_runtime.hydro.bem.solve import (
    MAX_PRONY_AMPLITUDE,
    checked_prony_fit,
    radiation_sweep,
)

pytestmark = pytest.mark.bem

#: k H of the thesis-final road (H0 = 1.6 m) at 4.75 rad/s, where unseeded draws were
#: degenerate in 2 of 8 (amplitudes 12-26)
KH_DEGENERATE_BEFORE = 3.68


@pytest.mark.parametrize("kh", [0.5, 1.7, KH_DEGENERATE_BEFORE])
def test_prony_fit_is_reproducible_and_sane(kh):
    fits = []
    for _ in range(3):
        green = cpt.Delhommeau()
        checked_prony_fit(green, kh)
        fits.append(green.find_best_exponential_decomposition(kh))
    for fit in fits[1:]:
        np.testing.assert_array_equal(fit, fits[0])
    assert np.abs(fits[0][1]).max() <= MAX_PRONY_AMPLITUDE


def test_cold_finite_depth_sweeps_are_identical(tmp_path):
    """Two cold sweeps (separate caches, fresh Green functions) give the same coefficients."""
    geometry = RoadGeometry((4.5, 5.5, 4.5), 5.4, 0.164, 1.6)
    runs = [radiation_sweep(geometry, [2.5, 4.75], MeshSettings(0.6), cache_dir=tmp_path / d,
                            progress=False) for d in ("a", "b")]
    np.testing.assert_array_equal(runs[0].added_mass, runs[1].added_mass)
    np.testing.assert_array_equal(runs[0].damping, runs[1].damping)
